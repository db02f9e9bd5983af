# run and compare against the command line's files for the same scenario:
# the same summary (wall times aside) and the same histories, column by column.
import numpy as np
import pytest
import trainbridge

from conftest import TESTDATA, cli_error, read_csv, read_json, run_cli, without_wall_times


def assert_same_columns(python, written, time_s):
    # The files hold 9 significant digits.
    assert list(python) == [c for c in written if c != "time_s"]
    np.testing.assert_allclose(time_s, written["time_s"], rtol=1e-8, atol=1e-12)
    for name, values in python.items():
        scale = max(np.abs(values).max(), 1e-300)
        np.testing.assert_allclose(values, written[name], rtol=0, atol=1e-8 * scale, err_msg=name)


@pytest.mark.parametrize("solver", ["monolithic", "staggered", "moving-load"])
def test_a_run_returns_what_the_command_line_writes(quarter_car, tmp_path, solver):
    run_cli("run", quarter_car, "--solver", solver, "-o", tmp_path)
    r = trainbridge.run(quarter_car, solver=solver)
    assert without_wall_times(r["summary"]) == without_wall_times(read_json(tmp_path / "summary.json"))
    assert_same_columns(r["bridge"], read_csv(tmp_path / "bridge.csv"), r["time_s"])
    assert_same_columns(r["wheel_rail"], read_csv(tmp_path / "wheel_rail.csv"), r["time_s"])
    if solver != "moving-load":
        assert_same_columns(r["vehicles"], read_csv(tmp_path / "vehicles.csv"), r["time_s"])
    else:
        assert r["vehicles"] == {}
    assert r["modal"]["q"].shape == (len(r["time_s"]), r["summary"]["modes"])


def test_the_bridge_outputs_are_the_modal_histories_read_through_the_recovery_rows(quarter_car):
    r = trainbridge.run(quarter_car)
    bridge = trainbridge.bridge_modes(TESTDATA / "coupling" / "yang_yau_beam.toml")
    row = bridge["shapes"]["outputs"]["midspan"]["row"]
    np.testing.assert_allclose(r["bridge"]["midspan_displacement_m"], r["modal"]["q"] @ row, rtol=1e-12, atol=0)


def test_compare_returns_what_the_command_line_writes(quarter_car, tmp_path):
    run_cli("compare", quarter_car, "-o", tmp_path)
    c = trainbridge.compare(quarter_car)
    written = read_json(tmp_path / "compare.json")
    assert without_wall_times(c["compare"]) == without_wall_times(written)
    assert sorted(c["runs"]) == ["monolithic", "moving-load", "staggered"]
    for solver, run in c["runs"].items():
        assert without_wall_times(run["summary"]) == without_wall_times(read_json(tmp_path / solver / "summary.json"))


def test_an_unknown_solver_raises_input_error(quarter_car):
    with pytest.raises(trainbridge.InputError, match="monolithic"):
        trainbridge.run(quarter_car, solver="euler")


def test_a_bad_scenario_file_raises_the_command_lines_message(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text((TESTDATA / "coupling" / "quarter_car_scenario.toml").read_text().replace(
        "speed_kmh = 100", "speed_kmh = -100"))
    # Its train and bridge are beside the original.
    for name in ["quarter_car_train.toml", "yang_yau_beam.toml", "quarter_car.urdf"]:
        (tmp_path / name).write_text((TESTDATA / "coupling" / name).read_text())
    with pytest.raises(trainbridge.InputError) as e:
        trainbridge.run(bad)
    assert str(e.value) == cli_error("run", bad, "-o", tmp_path / "out")
    assert not (tmp_path / "out").exists()


def test_a_sweep_returns_what_the_command_line_writes(quarter_car, tmp_path):
    run_cli("sweep", quarter_car, "--from-kmh", 80, "--to-kmh", 120, "--step-kmh", 20, "-o", tmp_path / "cli")
    swept = trainbridge.sweep(quarter_car, from_kmh=80, to_kmh=120, step_kmh=20, jobs=1)
    assert without_wall_times(swept) == without_wall_times(read_json(tmp_path / "cli" / "sweep.json"))
    # Its cases, when kept, are those the command line keeps: the same sweep resumes from either.
    kept = trainbridge.sweep(quarter_car, from_kmh=80, to_kmh=120, step_kmh=20, cases_dir=tmp_path / "cli")
    assert kept == read_json(tmp_path / "cli" / "sweep.json")


def test_a_sweep_whose_speeds_are_reversed_raises_input_error(quarter_car):
    with pytest.raises(trainbridge.InputError, match="below the first"):
        trainbridge.sweep(quarter_car, from_kmh=300, to_kmh=200)
