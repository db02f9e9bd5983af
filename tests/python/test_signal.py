# oma and comfort on arrays against the command line on the same records
# written as CSV, and against what the records are known to hold.
import math

import numpy as np
import pytest
import trainbridge

from conftest import SOURCE, cli_error, read_json, run_cli

SEVEN_SPANS = SOURCE / "bridge" / "verification" / "seven_spans.toml"


def read_records(path):
    """A records CSV as {channel: array} without its time column, and its sampling frequency."""
    table = np.genfromtxt(path, delimiter=",", names=True)
    names = [n for n in table.dtype.names if n != "time_s"]
    fs = 1 / np.diff(table["time_s"]).mean()
    return {n: table[n] for n in names}, fs


def without(j, key):
    return {k: v for k, v in j.items() if k != key}


def test_oma_on_arrays_is_the_command_lines(tmp_path):
    csv = tmp_path / "ambient.csv"
    run_cli("ambient", SEVEN_SPANS, "--duration", 120, "--fs", 50, "--channels", "span1_midspan,span2_midspan",
            "-o", csv)
    run_cli("oma", csv, "--refs", "span1_midspan", "--orders", "2:20", "--model", SEVEN_SPANS,
            "--cache", tmp_path / "cache", "-o", tmp_path / "oma")
    records, fs = read_records(csv)
    assert fs == pytest.approx(50)
    found = trainbridge.oma(records, refs=["span1_midspan"], fs_hz=50, orders=(2, 20), model=SEVEN_SPANS,
                            cache_dir=tmp_path / "cache")
    assert without(found["modes"], "records") == without(read_json(tmp_path / "oma" / "modes.json"), "records")
    assert found["stabilisation"] == read_json(tmp_path / "oma" / "stabilisation.json")
    # The spans' first bending, 3.62 Hz, found and matched with the model.
    first = found["modes"]["modes"][0]
    assert first["frequency_hz"] == pytest.approx(3.62, rel=0.01)
    assert first["model"]["mac"] > 0.95


def test_a_2d_array_with_its_channels_is_the_dict(tmp_path):
    t = np.arange(0, 60, 0.02)
    rng = np.random.default_rng(1)
    a = np.column_stack([np.sin(2 * math.pi * 3 * t), np.sin(2 * math.pi * 3 * t + 0.3)]) + 0.1 * rng.standard_normal((len(t), 2))
    as_array = trainbridge.oma(a, channels=["x", "y"], refs=["x"], fs_hz=50, orders=(2, 10))
    as_dict = trainbridge.oma({"x": a[:, 0], "y": a[:, 1]}, refs=["x"], fs_hz=50, orders=(2, 10))
    assert as_array == as_dict


def test_an_unknown_reference_raises_the_command_lines_message(tmp_path):
    csv = tmp_path / "ambient.csv"
    run_cli("ambient", SEVEN_SPANS, "--duration", 20, "--fs", 50, "--channels", "span1_midspan", "-o", csv)
    records, _ = read_records(csv)
    with pytest.raises(trainbridge.InputError) as e:
        trainbridge.oma(records, refs=["nowhere"], fs_hz=50)
    # The same words after the records' name (the file's path there, "the records" here).
    assert str(e.value) == "the records: " + cli_error("oma", csv, "--refs", "nowhere").split(": ", 1)[1]


@pytest.mark.parametrize("records, message", [
    ({"x": [1.0, float("nan"), 2.0]}, "not a finite number"),
    ({"x": [1.0, 2.0, 3.0], "y": [1.0, 2.0]}, "has 2 samples"),
    ({"x": "abc"}, "1-D array"),
    ({}, "no channel"),
])
def test_bad_records_raise_input_error(records, message):
    with pytest.raises(trainbridge.InputError, match=message):
        trainbridge.oma(records, refs=["x"], fs_hz=50)


def test_channels_that_are_no_list_of_names_raise_input_error():
    with pytest.raises(trainbridge.InputError, match="list of names"):
        trainbridge.oma(np.zeros((100, 3)), channels="abc", refs=["a"], fs_hz=50)


def write_sines(path, fs, duration_s, columns):
    t = np.arange(0, duration_s, 1 / fs)
    table = np.column_stack([t] + [a * np.sin(2 * math.pi * f * t) for _, a, f in columns])
    header = ",".join(["time_s"] + [name for name, _, _ in columns])
    np.savetxt(path, table, delimiter=",", header=header, comments="", fmt="%.17g")
    return t, table


def test_comfort_on_arrays_is_the_command_lines(tmp_path):
    csv = tmp_path / "sines.csv"
    columns = [("v3_floor_centre_vertical_mps2", 0.5, 4.0), ("v3_floor_centre_lateral_mps2", 0.2, 1.0)]
    write_sines(csv, 200, 60, columns)
    run_cli("comfort", csv, "-o", tmp_path / "comfort")
    records, fs = read_records(csv)
    got = trainbridge.comfort(records, fs_hz=fs)
    written = read_json(tmp_path / "comfort" / "comfort.json")
    assert without(got, "records") == without(written, "records")
    # A sine's RMS is its amplitude over the square root of two.
    for name, amplitude, _ in columns:
        assert got["channels"][name]["rms_mps2"] == pytest.approx(amplitude / math.sqrt(2), rel=1e-3)


def test_a_runs_car_bodies_have_comfort_indices(quarter_car):
    r = trainbridge.run(quarter_car)
    fs = 1 / (r["time_s"][1] - r["time_s"][0])
    got = trainbridge.comfort(r["vehicles"], fs_hz=fs)
    assert "v1_carbody_vertical_acceleration_mps2" in got["channels"]
    peak = np.abs(r["vehicles"]["v1_carbody_vertical_acceleration_mps2"]).max()
    assert got["channels"]["v1_carbody_vertical_acceleration_mps2"]["max_abs_mps2"] == peak


def test_an_unknown_weighting_raises_input_error():
    with pytest.raises(trainbridge.InputError, match="Wb"):
        trainbridge.comfort({"a_vertical_mps2": np.zeros(1000)}, fs_hz=100, vertical_weighting="Wk")
