# vehicle_modes and bridge_modes against the command line's --json, and the
# shapes at the rail lines against the closed form of a simply supported beam.
import json
import math

import numpy as np
import pytest
import trainbridge

from conftest import SOURCE, TESTDATA, cli_error, run_cli, without_wall_times


def test_vehicle_modes_are_those_of_the_command_line():
    urdf = SOURCE / "vehicles" / "etr500y_passenger_car.urdf"
    _, out, _ = run_cli("vehicle-modes", urdf, "--json")
    assert trainbridge.vehicle_modes(urdf) == json.loads(out)


def test_bridge_modes_of_a_closed_form_beam_are_those_of_the_command_line():
    beam = SOURCE / "bridge" / "verification" / "simply_supported_beam.toml"
    _, out, _ = run_cli("bridge-modes", beam, "--json")
    modes = trainbridge.bridge_modes(beam)
    shapes = modes.pop("shapes")
    assert modes == json.loads(out)
    assert set(shapes) == {"rail_lines", "outputs"}


def test_beam_shapes_at_the_rail_are_the_mass_normalised_sines():
    # phi_n(x) = sqrt(2 / (m L)) sin(n pi x / L), the beam's own closed form.
    beam = SOURCE / "bridge" / "verification" / "simply_supported_beam.toml"
    L, m = 25.0, 2303.0
    modes = trainbridge.bridge_modes(beam)
    (line,) = modes["shapes"]["rail_lines"].values()
    x = line["x_m"]
    n = np.arange(1, len(modes["modes"]) + 1)
    expected = math.sqrt(2 / (m * L)) * np.sin(np.outer(x, n) * math.pi / L)
    assert line["vertical_m"].shape == (len(x), len(n))
    np.testing.assert_allclose(line["vertical_m"], expected, rtol=0, atol=1e-14)
    f1 = modes["modes"][0]["frequency_hz"]
    assert f1 == pytest.approx(math.pi / (2 * L**2) * math.sqrt(2.87e9 / m), rel=1e-9)


def test_a_solved_span_is_the_command_lines_and_its_sensor_rows_read_its_shapes():
    span = SOURCE / "bridge" / "sesia" / "span2-beam.toml"
    _, out, _ = run_cli("bridge-modes", span, "--modes", "8", "--json")
    modes = trainbridge.bridge_modes(span, modes=8)
    shapes = modes.pop("shapes")
    assert without_wall_times(modes) == without_wall_times(json.loads(out))
    assert modes["max_relative_residual"] < 1e-8
    rows = shapes["outputs"]
    assert all(r["row"].shape == (8,) for r in rows.values())
    assert {r["quantity"] for r in rows.values()} <= {"displacement", "strain", "force"}


def test_a_missing_vehicle_file_raises_the_command_lines_message():
    missing = TESTDATA / "no_such_vehicle.urdf"
    with pytest.raises(trainbridge.InputError) as e:
        trainbridge.vehicle_modes(missing)
    assert str(e.value) == cli_error("vehicle-modes", missing)


def test_a_bad_vehicle_raises_the_command_lines_message():
    bad = TESTDATA / "bad_negative_mass.urdf"
    with pytest.raises(trainbridge.InputError) as e:
        trainbridge.vehicle_modes(bad)
    assert str(e.value) == cli_error("vehicle-modes", bad)


@pytest.mark.parametrize("kwargs", [{"modes": 0}, {"modes": 10**6}, {"modes": 10**20}, {"modes": 2.5}, {"fmax_hz": -1.0},
                                    {"fmax_hz": "20"}, {"modes": 3, "fmax_hz": 20.0}])
def test_a_mode_request_out_of_range_raises_input_error(kwargs):
    beam = SOURCE / "bridge" / "verification" / "simply_supported_beam.toml"
    with pytest.raises(trainbridge.InputError):
        trainbridge.bridge_modes(beam, **kwargs)
