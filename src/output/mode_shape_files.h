// What `bridge-modes --vtk DIR` writes for ParaView: DIR/modes.vtu, the
// bridge with every mode's mass-normalised shape as point data (mode_001,
// mode_002, ...: the translations ux, uy, uz; warp by one to see it), and the
// modes' frequency_hz, damping_ratio and description as field data. An FE
// model is drawn as it is meshed: beams, springs and links as lines, shells
// as quads, solids as hexahedra, point masses as vertices, each cell's
// element_kind (cell data) indexing the field data's element_kinds. A
// bridge without a mesh (a closed form, a modal file or table) is drawn as
// its rail lines, polylines at rail level.
#pragma once

#include "output/mode_summaries.h"
#include "output/vtk_files.h"

#include <string>

namespace tb {

// The bridge's rail lines into g: a polyline each, at rail level (z = 0).
void addRailLines(VtkGrid& g, const ModalBridge& b);

VtkGrid makeFeModeGrid(const ViaductModes& m, double damping_ratio);
VtkGrid makeRailLineModeGrid(const ModalBridge& b);

// DIR/modes.vtu, whole or not at all; DIR must exist.
void writeModeShapeFiles(const BridgeModesReport& report, const std::string& dir);

}  // namespace tb
