#!/usr/bin/env python3
"""One mode shape of a bridge-modes --vtk file, rendered as ParaView shows
it after Warp By Vector: the mesh displaced by the mode (scaled so that its
largest displacement is 6% of the model's size), coloured by the
displacement's magnitude, over the undeformed mesh in grey, with the mode's
frequency and label from the file's field data as the title.

usage: mode_view.py MODES.vtu MODE OUT.png [--azimuth DEG] [--elevation DEG]
Needs Debian's python3-vtk9 and a display (tools/plot/mode_view runs it in xvfb).
"""
import argparse

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkFiltersCore import vtkArrayCalculator
from vtkmodules.vtkFiltersGeneral import vtkWarpVector
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
from vtkmodules.vtkRenderingCore import (vtkActor, vtkDataSetMapper, vtkRenderer, vtkRenderWindow, vtkTextActor,
                                         vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL back end)
import vtkmodules.vtkRenderingFreeType  # noqa: F401  (text)

parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
parser.add_argument("vtu")
parser.add_argument("mode", type=int, help="from 1")
parser.add_argument("out")
parser.add_argument("--azimuth", type=float, default=-35.0)
parser.add_argument("--elevation", type=float, default=25.0)
args = parser.parse_args()

reader = vtkXMLUnstructuredGridReader()
reader.SetFileName(args.vtu)
reader.Update()
grid = reader.GetOutput()
name = f"mode_{args.mode:03d}"
if grid.GetPointData().GetArray(name) is None:
    raise SystemExit(f"{args.vtu}: no {name} (the file has {grid.GetPointData().GetNumberOfArrays()} modes)")
fields = grid.GetFieldData()
frequency = vtk_to_numpy(fields.GetArray("frequency_hz"))[args.mode - 1]
descriptions = fields.GetAbstractArray("description")
label = descriptions.GetValue(args.mode - 1)

u = vtk_to_numpy(grid.GetPointData().GetArray(name))
largest = np.linalg.norm(u, axis=1).max()
bounds = np.array(grid.GetBounds()).reshape(3, 2)
size = (bounds[:, 1] - bounds[:, 0]).max()

magnitude = vtkArrayCalculator()
magnitude.SetInputData(grid)
magnitude.AddVectorArrayName(name)
magnitude.SetFunction(f"mag({name})")
magnitude.SetResultArrayName("magnitude")
warp = vtkWarpVector()
warp.SetInputConnection(magnitude.GetOutputPort())
warp.SetInputArrayToProcess(0, 0, 0, 0, name)
scale = 0.06 * size / largest
warp.SetScaleFactor(scale)
surface = vtkDataSetSurfaceFilter()
surface.SetInputConnection(warp.GetOutputPort())

lut = vtkLookupTable()
lut.SetHueRange(0.667, 0.0)
lut.Build()
mapper = vtkDataSetMapper()
mapper.SetInputConnection(surface.GetOutputPort())
mapper.SetScalarModeToUsePointFieldData()
mapper.SelectColorArray("magnitude")
mapper.SetLookupTable(lut)
mapper.SetScalarRange(0, largest)
deformed = vtkActor()
deformed.SetMapper(mapper)

still = vtkDataSetMapper()
still.SetInputData(grid)
still.ScalarVisibilityOff()
undeformed = vtkActor()
undeformed.SetMapper(still)
undeformed.GetProperty().SetRepresentationToWireframe()
undeformed.GetProperty().SetColor(0.6, 0.6, 0.6)
undeformed.GetProperty().SetOpacity(0.25)

title = vtkTextActor()
title.SetInput(f"mode {args.mode}: {frequency:.2f} Hz, {label}\n(displacement x {scale:.3g}, "
               "coloured by its magnitude)")
title.GetTextProperty().SetFontSize(22)
title.GetTextProperty().SetColor(0, 0, 0)
title.SetPosition(20, 20)
bar = vtkScalarBarActor()
bar.SetLookupTable(lut)
bar.SetTitle("|u| (m, mass-normalised)")
bar.GetTitleTextProperty().SetColor(0, 0, 0)
bar.GetLabelTextProperty().SetColor(0, 0, 0)
bar.SetNumberOfLabels(3)
bar.SetWidth(0.07)
bar.SetPosition(0.9, 0.15)
bar.GetTitleTextProperty().SetFontSize(14)

renderer = vtkRenderer()
renderer.SetBackground(1, 1, 1)
for a in (undeformed, deformed, title, bar):
    renderer.AddActor(a)
window = vtkRenderWindow()
window.SetOffScreenRendering(1)
window.SetSize(1400, 800)
window.AddRenderer(renderer)
# From the side (-y), z up, then turned about z and raised.
centre = bounds.mean(axis=1)
camera = renderer.GetActiveCamera()
camera.SetFocalPoint(*centre)
camera.SetPosition(*(centre - np.array([0, 2 * size, 0])))
camera.SetViewUp(0, 0, 1)
camera.Azimuth(args.azimuth)
camera.Elevation(args.elevation)
camera.OrthogonalizeViewUp()
renderer.ResetCamera()
camera.Zoom(1.2)
window.Render()
image = vtkWindowToImageFilter()
image.SetInput(window)
image.Update()
writer = vtkPNGWriter()
writer.SetFileName(args.out)
writer.SetInputConnection(image.GetOutputPort())
writer.Write()
print(args.out)
