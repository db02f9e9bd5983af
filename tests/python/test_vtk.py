# bridge-modes --vtk: the files VTK's own reader opens, with the mesh's
# points and cells as the model file lists them, and mode shapes that are
# the closed form's, the modal file's and --json's.
import json
import math
import tomllib
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

import trainbridge

from conftest import SOURCE, TESTDATA, read_csv, read_json, run_cli

# Each element kind's VTK cell (line, quad, hexahedron, vertex), in the order the file's are drawn.
VTK_TYPES = {"beam": 3, "shell": 9, "solid": 12, "spring": 3, "rigid_link": 3, "coupled_dofs": 3, "mass": 1}
DRAWN_ORDER = ["beam", "shell", "solid", "spring", "link", "mass"]


def drawn_order(element):
    kind = "link" if element["type"] in ("rigid_link", "coupled_dofs") else element["type"]
    return DRAWN_ORDER.index(kind)


def read_vtu(path):
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(str(path))
    reader.Update()
    assert reader.GetErrorCode() == 0
    grid = reader.GetOutput()
    assert grid.GetNumberOfPoints() > 0
    return grid


def field_strings(grid, name):
    a = grid.GetFieldData().GetAbstractArray(name)
    return [a.GetValue(i) for i in range(a.GetNumberOfValues())]


def field_numbers(grid, name):
    return vtk_to_numpy(grid.GetFieldData().GetArray(name))


def mode(grid, k):
    return vtk_to_numpy(grid.GetPointData().GetArray(f"mode_{k:03d}"))


@pytest.mark.parametrize("model", ["beam.toml", "shells.toml", "solid_bar.toml"])
def test_an_fe_model_is_drawn_element_for_element(model, tmp_path):
    path = TESTDATA / "bridge" / model
    _, out, _ = run_cli("bridge-modes", path, "--modes", 3, "--json", "--vtk", tmp_path)
    listed = json.loads(out)
    grid = read_vtu(tmp_path / "modes.vtu")
    fe = tomllib.loads(path.read_text())
    np.testing.assert_array_equal(vtk_to_numpy(grid.GetPoints().GetData()), np.array(fe["nodes"], dtype=float))
    cells = sorted(fe["elements"], key=drawn_order)  # stable: in file order within a kind
    assert grid.GetNumberOfCells() == len(cells)
    for i, e in enumerate(cells):
        assert grid.GetCellType(i) == VTK_TYPES[e["type"]]
        ids = grid.GetCell(i).GetPointIds()
        assert [ids.GetId(j) for j in range(ids.GetNumberOfIds())] == e.get("nodes", [e.get("node")])
    kinds = field_strings(grid, "element_kinds")
    drawn = vtk_to_numpy(grid.GetCellData().GetArray("element_kind"))
    assert [kinds[int(k)] for k in drawn] == [DRAWN_ORDER[drawn_order(e)].replace("mass", "point_mass") for e in cells]
    assert list(field_numbers(grid, "frequency_hz")) == [m["frequency_hz"] for m in listed["modes"]]
    assert field_strings(grid, "description") == [m["description"] for m in listed["modes"]]
    assert mode(grid, 3).shape == (len(fe["nodes"]), 3)
    assert grid.GetPointData().GetArray("mode_004") is None


def test_the_solid_bars_first_mode_is_axial_and_held_where_supported(tmp_path):
    path = TESTDATA / "bridge" / "solid_bar.toml"
    run_cli("bridge-modes", path, "--modes", 1, "--vtk", tmp_path)
    grid = read_vtu(tmp_path / "modes.vtu")
    u = mode(grid, 1)
    x = vtk_to_numpy(grid.GetPoints().GetData())[:, 0]
    np.testing.assert_array_equal(u[:, 1:], 0)  # every node held laterally
    np.testing.assert_array_equal(u[x == 0, 0], 0)
    # A quarter wave: the far end moves most, the middle sin(pi/4) of it in the continuum
    # and a little more in two linear elements (their k h = pi / 4 dispersion).
    assert abs(u[x == 2, 0]).min() > abs(u[x == 1, 0]).max() > 0


def test_a_closed_form_beam_is_drawn_as_its_rail_line_with_its_sines(tmp_path):
    beam = SOURCE / "bridge" / "verification" / "simply_supported_beam.toml"
    run_cli("bridge-modes", beam, "--vtk", tmp_path)
    grid = read_vtu(tmp_path / "modes.vtu")
    L, m = 25.0, 2303.0
    x = vtk_to_numpy(grid.GetPoints().GetData())[:, 0]
    assert grid.GetNumberOfCells() == 1 and grid.GetCellType(0) == 4  # one polyline
    for k in range(1, 11):
        np.testing.assert_allclose(mode(grid, k)[:, 2], math.sqrt(2 / (m * L)) * np.sin(k * math.pi * x / L),
                                   rtol=0, atol=1e-14)


def test_a_viaducts_shapes_at_its_rails_are_the_modal_files(tmp_path):
    span = SOURCE / "bridge" / "sesia" / "span2-beam.toml"
    run_cli("bridge-modes", span, "--modes", 6, "-o", tmp_path / "modal.json", "--vtk", tmp_path / "vtk")
    grid = read_vtu(tmp_path / "vtk" / "modes.vtu")
    points = vtk_to_numpy(grid.GetPoints().GetData())
    modal = read_json(tmp_path / "modal.json")
    assert list(field_numbers(grid, "frequency_hz")) == [m["frequency_hz"] for m in modal["modes"]]
    for line in modal["rail_lines"]:
        vertical = np.array(line["vertical_m"])
        for node, x in enumerate(line["x_m"]):
            here = np.flatnonzero((abs(points[:, 0] - x) < 1e-9) & (abs(points[:, 1] - line["y_m"]) < 1e-9))
            assert len(here) > 0, f"{line['name']} node at x = {x} m"
            uz = np.array([mode(grid, k + 1)[here, 2] for k in range(6)])  # modes x candidates
            matches = [np.allclose(uz[:, c], vertical[node], rtol=1e-12, atol=0) for c in range(len(here))]
            assert any(matches), f"{line['name']} node at x = {x} m"


def test_a_runs_frames_show_the_rail_and_the_wheels_where_the_run_has_them(quarter_car, tmp_path):
    run_cli("run", quarter_car, "-o", tmp_path / "out", "--vtk", tmp_path / "vtk", "--vtk-rate", 100)
    steps = ET.parse(tmp_path / "vtk" / "run.pvd").getroot().find("Collection").findall("DataSet")
    bridge = read_csv(tmp_path / "out" / "bridge.csv")
    time_s = bridge["time_s"]
    # 1000 Hz of output at 100 frames per second: every tenth sample.
    assert len(steps) == len(range(0, len(time_s), 10))
    for n, step in enumerate(steps[::25]):
        k = 250 * n
        assert float(step.get("timestep")) == pytest.approx(time_s[k], abs=1e-9)
        grid = read_vtu(tmp_path / "vtk" / step.get("file"))
        points = vtk_to_numpy(grid.GetPoints().GetData())
        u = vtk_to_numpy(grid.GetPointData().GetArray("displacement"))
        # The beam's rail line is the beam: at midspan, the recovery row's displacement.
        mid = np.flatnonzero((abs(points[:, 0] - 12.5) < 1e-9))
        assert grid.GetCellType(0) == 4 and len(mid) >= 1
        assert u[mid[0], 2] == pytest.approx(bridge["midspan_displacement_m"][k], rel=1e-6, abs=1e-12)
        parts = field_strings(grid, "parts")
        part = [parts[int(p)] for p in vtk_to_numpy(grid.GetCellData().GetArray("part"))]
        assert part.count("rail") == 1
        assert part.count("wheel") == 2  # the quarter car's wheelset, both wheels
        assert part.count("body") == 1   # its sprung mass
        wheels = [c for c in range(grid.GetNumberOfCells()) if part[c] == "wheel"]
        # A wheel runs on the rail: its displacement is the rail's where it stands.
        x = points[grid.GetCell(wheels[0]).GetPointId(0), 0]
        rail = [grid.GetCell(0).GetPointId(j) for j in range(grid.GetCell(0).GetNumberOfPoints())]
        expected = np.interp(x, points[rail, 0], u[rail, 2], left=0, right=0)
        assert u[grid.GetCell(wheels[0]).GetPointId(0), 2] == pytest.approx(expected, rel=1e-9, abs=1e-15)


def test_a_runs_wheels_stand_on_their_tracks_rails(tmp_path):
    # The quarter car on track 2 of the span model: its wheels are drawn on that track's two rails.
    scenario = tmp_path / "track2.toml"
    scenario.write_text(f'''train = "{TESTDATA / "coupling" / "quarter_car_train.toml"}"
bridge = "{SOURCE / "bridge" / "sesia" / "span2-beam.toml"}"
speed_kmh = 100
modes = 8
track = 2
approach_m = 2
free_vibration_s = 0.1
cache_dir = "{tmp_path / "cache"}"
[output]
points = ["2B08Z"]
strains = []
studs = []
''')
    run_cli("run", scenario, "-o", tmp_path / "out", "--vtk", tmp_path / "vtk", "--vtk-rate", 5)
    grid = read_vtu(tmp_path / "vtk" / "run_00001.vtu")
    points = vtk_to_numpy(grid.GetPoints().GetData())
    parts = field_strings(grid, "parts")
    part = [parts[int(p)] for p in vtk_to_numpy(grid.GetCellData().GetArray("part"))]
    modal = trainbridge.bridge_modes(SOURCE / "bridge" / "sesia" / "span2-beam.toml", modes=8)
    rails = modal["shapes"]["rail_lines"]
    wheel_y = sorted(points[grid.GetCell(c).GetPointId(0), 1] for c in range(len(part)) if part[c] == "wheel")
    assert wheel_y == pytest.approx(sorted([rails["track2_right"]["y_m"], rails["track2_left"]["y_m"]]), abs=1e-12)
    (body,) = [c for c in range(len(part)) if part[c] == "body"]
    assert points[grid.GetCell(body).GetPointId(0), 1] == pytest.approx(sum(wheel_y) / 2, abs=1e-12)


@pytest.mark.parametrize("args", [["-o", "{d}", "--vtk", "{d}"], ["-o", "{d}/a", "--vtk-rate", "10"]])
def test_vtk_options_that_cannot_hold_are_bad_input(quarter_car, tmp_path, args):
    code, _, err = run_cli("run", quarter_car, *[a.format(d=tmp_path) for a in args], check=False)
    assert code == 2, err
    assert "error: " in err
