# The Python module's tests run beside the command line: every function is
# checked against what `trainbridge` writes for the same input. ctest sets
# PYTHONPATH to the built module and names the binary and the source tree.
import csv
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

SOURCE = pathlib.Path(os.environ["TRAINBRIDGE_SOURCE_DIR"])
BINARY = os.environ["TRAINBRIDGE_BINARY"]
TESTDATA = SOURCE / "tests" / "testdata"


def run_cli(*args, check=True):
    """The command line on args: (exit code, stdout, stderr)."""
    p = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"trainbridge {' '.join(map(str, args))}: exit {p.returncode}\n{p.stderr}")
    return p.returncode, p.stdout, p.stderr


def cli_error(*args):
    """The message the command line prints for bad input (exit code 2), without its 'error: '."""
    code, _, err = run_cli(*args, check=False)
    assert code == 2, err
    lines = [l for l in err.splitlines() if l.startswith("error: ")]
    assert len(lines) == 1, err
    return lines[0][len("error: "):]


def read_csv(path):
    """A CSV file the command line wrote, as {column: array}."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, values = rows[0], np.array(rows[1:], dtype=float)
    return {name: values[:, k] for k, name in enumerate(header)}


def read_json(path):
    return json.loads(pathlib.Path(path).read_text())


def without_wall_times(j):
    """A summary without the fields that time the run, which differ run to run."""
    if isinstance(j, dict):
        return {k: without_wall_times(v) for k, v in j.items() if k != "wall_time_s"}
    if isinstance(j, list):
        return [without_wall_times(v) for v in j]
    return j


@pytest.fixture
def quarter_car():
    """Yang & Yau's sprung mass over their beam: a run of a second."""
    return TESTDATA / "coupling" / "quarter_car_scenario.toml"
