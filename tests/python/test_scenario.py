# Scenarios from Python: a file, a dict, the embedded default, and one
# updated key by key, each read as the command line reads the same TOML.
import pytest
import trainbridge

from conftest import SOURCE, TESTDATA, cli_error, read_json, run_cli, without_wall_times


def test_the_default_is_the_command_lines_default_job():
    s = trainbridge.read_scenario()
    assert s.speed_kmh == pytest.approx(288)
    assert s.solver == "monolithic"
    assert s.points == ["2B08Z", "2C06Z", "2C12Z"]
    assert s.to_dict()["speed_kmh"] == 288
    assert s.base_dir == str(SOURCE / "bridge" / "sesia")


def test_a_dict_runs_as_the_file_it_was_read_from(quarter_car):
    as_dict = trainbridge.read_scenario(quarter_car).to_dict()
    from_dict = trainbridge.run(as_dict, base_dir=quarter_car.parent)
    from_file = trainbridge.run(quarter_car)
    assert without_wall_times(from_dict["summary"]) == without_wall_times(from_file["summary"])


def test_an_updated_scenario_runs_as_the_edited_file(quarter_car, tmp_path):
    edited = tmp_path / "edited.toml"
    edited.write_text(quarter_car.read_text().replace("speed_kmh = 100", "speed_kmh = 140"))
    for name in ["quarter_car_train.toml", "yang_yau_beam.toml", "quarter_car.urdf"]:
        (tmp_path / name).write_text((quarter_car.parent / name).read_text())
    run_cli("run", edited, "-o", tmp_path / "out")
    s = trainbridge.read_scenario(quarter_car).updated({"speed_kmh": 140})
    assert s.speed_kmh == pytest.approx(140)
    assert without_wall_times(trainbridge.run(s)["summary"]) == without_wall_times(
        read_json(tmp_path / "out" / "summary.json"))


def test_an_update_merges_tables_key_by_key(quarter_car):
    s = trainbridge.read_scenario(quarter_car).updated({"output": {"rate_hz": 500}})
    d = s.to_dict()
    assert d["output"]["rate_hz"] == 500
    assert d["output"]["points"] == ["midspan"]
    assert d["contact"] == {"law": "hertz"}


def test_a_bad_value_in_a_dict_names_its_key(quarter_car):
    d = trainbridge.read_scenario(quarter_car).to_dict()
    d["speed_kmh"] = "fast"
    with pytest.raises(trainbridge.InputError, match="speed_kmh"):
        trainbridge.run(d, base_dir=quarter_car.parent)


def test_an_unknown_key_raises_what_the_command_line_says_of_the_file(quarter_car, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("speed_mph = 60\n" + quarter_car.read_text())  # at the top: a key of the scenario's own table
    file_message = cli_error("run", bad, "-o", tmp_path / "out")
    d = trainbridge.read_scenario(quarter_car).to_dict()
    d["speed_mph"] = 60
    with pytest.raises(trainbridge.InputError) as e:
        trainbridge.read_scenario(d, base_dir=quarter_car.parent)
    # The same words, naming the dict instead of the file and its line.
    assert str(e.value).split(": ", 1)[1] == file_message.split(": ", 1)[1]
    assert str(e.value).startswith("the scenario dict: ")


def test_a_value_of_no_toml_type_names_its_key(quarter_car):
    with pytest.raises(trainbridge.InputError, match=r"output\.points\[1\]: a value of type object"):
        trainbridge.read_scenario(quarter_car).updated({"output": {"points": ["midspan", object()]}})


def test_a_scenario_of_no_known_kind_is_a_type_error():
    with pytest.raises(TypeError, match="scenario"):
        trainbridge.run(42)
