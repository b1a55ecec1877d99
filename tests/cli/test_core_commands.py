"""The `simulate` and `asymptotics` commands: the built-in example and every kind of bad input."""

import json
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from hydrosleigh.cli import main

from hydro_testing import TENSOR_SCENARIO

GOOD_TENSOR = TENSOR_SCENARIO + """[time]
start = -20.0
stop = 20.0
samples = 101
"""

SYSTEM = """
[system]
algebra = "se3"
inertia = [[3,0,0,0,0.2,0],[0,4,0,0,0,0],[0,0,5,0,0,0],[0,0,0,2,0,0],[0.2,0,0,0,3,0],[0,0,0,0,0,4]]
constraints = [[0,0,0,0,0,1]]

[initial]
velocity = [0.1, 0.2, 0.3, 1.0, 0.5, 0.0]

[time]
start = 0
stop = 10
samples = 11
"""


def write(tmp_path, text, name="scenario.toml"):
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    return path


def test_builtin_example_from_installed_package(tmp_path):
    """`python -m hydrosleigh simulate` on the built-in example, as a user runs it."""
    out = tmp_path / "out"
    result = subprocess.run([sys.executable, "-m", "hydrosleigh", "simulate", "--out", str(out)],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    assert "clockwise circle" in result.stdout and "Theorem 4.2" in result.stdout
    header = (out / "trajectory.csv").read_text().splitlines()[0]
    assert header == "t,omega,v1,phi,x,y"
    summary = json.loads((out / "summary.json").read_text())
    assert summary["energy_drift"] == 0.0 and summary["asymptotics"]["Z"] != 0.0
    assert summary["asymptotics"]["center_distance"] > 0


def test_simulate_tensor_scenario_exact_and_numeric_agree(tmp_path):
    path = write(tmp_path, GOOD_TENSOR)
    for method in ("exact", "numeric"):
        assert main(["simulate", str(path), "--out", str(tmp_path / method), "--method", method, "--no-plot"]) == 0
    exact = np.loadtxt(tmp_path / "exact" / "trajectory.csv", delimiter=",", skiprows=1)
    numeric = np.loadtxt(tmp_path / "numeric" / "trajectory.csv", delimiter=",", skiprows=1)
    assert np.allclose(exact, numeric, atol=1e-8)
    summary = json.loads((tmp_path / "numeric" / "summary.json").read_text())
    assert summary["energy_drift"] < 1e-9 and summary["constraint_drift"] < 1e-12


def test_simulate_system_scenario(tmp_path, capsys):
    path = write(tmp_path, SYSTEM)
    assert main(["simulate", str(path), "--out", str(tmp_path / "o")]) == 0
    summary = json.loads((tmp_path / "o" / "summary.json").read_text())
    assert summary["algebra"] == "se3" and summary["constraint_drift"] < 1e-12
    assert "se3" in capsys.readouterr().out


def test_asymptotics_json_contract(tmp_path, capsys):
    path = write(tmp_path, GOOD_TENSOR)
    assert main(["asymptotics", str(path), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    required = ("J L1 L2 M N Z D E alpha beta c1 c2 radius center_distance turning_angle limit_rotation "
                "has_invariant_measure energy A sigma").split()
    assert all(key in data for key in required)
    assert data["radius"] == pytest.approx(1.5 / 4.4) and data["turning_angle"] is None


def test_asymptotics_classical_nulls(tmp_path, capsys):
    text = GOOD_TENSOR.replace("Z = 4.4", "Z = 0.0").replace("N = 14.2", "N = 6.1")
    assert main(["asymptotics", str(write(tmp_path, text)), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["radius"] is None and data["center_distance"] is None and data["turning_angle"] is not None


BAD = {
    "indefinite tensor": (GOOD_TENSOR.replace("J = 5.0", "J = 0.1"), "inertia", "positive definite"),
    "non-symmetric matrix": ("[inertia]\nmatrix = [[5, 0.9, 1.5], [-0.9, 6.1, 4.4], [1.5, 4.4, 14.2]]\n",
                             "inertia.matrix", "not symmetric"),
    "constraint violated": (GOOD_TENSOR.replace("v1 = -1.0", "v1 = -1.0\nv2 = 0.5"), "initial.v2", "v2 = 0"),
    "system velocity violates constraint": (SYSTEM.replace("1.0, 0.5, 0.0]", "1.0, 0.5, 0.7]"),
                                            "initial.velocity", "residual"),
    "dependent constraints": (SYSTEM.replace("constraints = [[0,0,0,0,0,1]]",
                                             "constraints = [[0,0,0,0,0,1], [0,0,0,0,0,2]]"),
                              "system.constraints", "dependent"),
    "unknown key": (GOOD_TENSOR.replace("omega = 0.3", "omega = 0.3\nspin = 2"), "initial.spin", "unknown key"),
    "unknown table": (GOOD_TENSOR + "\n[extra]\na = 1\n", "extra", "unknown table"),
    "missing key": (GOOD_TENSOR.replace("M = 6.1\n", ""), "inertia.M", "missing"),
    "wrong type": (GOOD_TENSOR.replace("J = 5.0", 'J = "five"'), "inertia.J", "must be a number"),
    "malformed TOML": (GOOD_TENSOR.replace("[initial]", "[initial"), "scenario.toml", "malformed TOML"),
    "NaN": (GOOD_TENSOR.replace("L1 = 1.5", "L1 = nan"), "inertia.L1", "finite"),
    "infinity": (GOOD_TENSOR.replace("omega = 0.3", "omega = inf"), "initial.omega", "finite"),
    "non-increasing time grid": (GOOD_TENSOR.replace("stop = 20.0", "stop = -30.0"), "time.stop", "greater"),
    "too few samples": (GOOD_TENSOR.replace("samples = 101", "samples = 1"), "time.samples", "between"),
    "samples not an integer": (GOOD_TENSOR.replace("samples = 101", "samples = 10.5"), "time.samples", "integer"),
    "both tensor and geometry": (GOOD_TENSOR + "\n[body]\nmass = 1.0\ninertia = 1.0\n", "inertia", "either"),
    "negative mass": ("[body]\nmass = -1.0\ninertia = 1.0\n", "body.mass", "positive"),
    "ellipse A < B": ('[body]\nmass = 1.0\ninertia = 1.0\n[shape]\nkind = "ellipse"\nsemi_axes = [1.0, 2.0]\n',
                      "shape.semi_axes", "A >= B"),
    "ellipse B <= 0": ('[body]\nmass = 1.0\ninertia = 1.0\n[shape]\nkind = "ellipse"\nsemi_axes = [1.0, 0.0]\n',
                       "shape.semi_axes", "positive"),
    "table is a value": ("initial = 3\n[inertia]\nJ = 1\n", "initial", "must be a table"),
    "time grid out of reach": (SYSTEM.replace("stop = 10", "stop = 1e40"), "t: reaching", "max_steps"),
}


CASES = [(case, command) for case in sorted(BAD) for command in ("simulate", "asymptotics")
         if command == "simulate" or "[system]" not in BAD[case][0]]


@pytest.mark.parametrize("case,command", CASES)
def test_bad_input_exit_2_one_line(tmp_path, capsys, case, command):
    text, field, message = BAD[case]
    path = write(tmp_path, text)
    args = [command, str(path)] + (["--out", str(tmp_path / "o"), "--no-plot"] if command == "simulate" else [])
    code = main(args)
    err = capsys.readouterr().err
    assert code == 2, err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert str(path) in err and field in err and message in err


def test_missing_file_and_directory(tmp_path, capsys):
    assert main(["simulate", str(tmp_path / "nope.toml"), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert "nope.toml" in err and "no such file" in err and err.count("\n") == 1
    assert main(["asymptotics", str(tmp_path)]) == 2
    assert "directory" in capsys.readouterr().err


def test_bad_arguments_exit_2(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["simulate", "--method", "magic"])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1


def test_asymptotics_rejects_system_scenario(tmp_path, capsys):
    assert main(["asymptotics", str(write(tmp_path, SYSTEM))]) == 2
    assert "planar sleigh" in capsys.readouterr().err


def test_system_scenario_rejects_exact(tmp_path, capsys):
    assert main(["simulate", str(write(tmp_path, SYSTEM)), "--method", "exact", "--out", str(tmp_path / "o")]) == 2
    assert "integrated numerically" in capsys.readouterr().err


def test_bad_input_subprocess_has_no_traceback(tmp_path):
    path = write(tmp_path, GOOD_TENSOR.replace("J = 5.0", "J = 0.1"))
    result = subprocess.run([sys.executable, "-m", "hydrosleigh", "asymptotics", str(path)],
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 2 and result.stderr.count("\n") == 1 and "Traceback" not in result.stderr


def test_error_names_the_matrix_entry_once(tmp_path, capsys):
    path = write(tmp_path, '[inertia]\nmatrix = [[1, 0, 0], [0, 1, "x"], [0, 0, 1]]\n')
    assert main(["asymptotics", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.count(str(path)) == 1 and "inertia.matrix[1][2]: must be a number" in err


@pytest.mark.parametrize("replace,field", [
    ("mass = 1.0", "mass = 1e300"), ("kind = \"ellipse\"", "kind = [1]"),
])
def test_absurd_values_are_clear_errors(tmp_path, capsys, replace, field):
    """Magnitudes that would overflow derived quantities, and a non-string shape kind: exit 2, one line."""
    text = '[body]\nmass = 1.0\ninertia = 1.0\n[shape]\nkind = "ellipse"\nsemi_axes = [2.0, 1.0]\n'
    path = write(tmp_path, text.replace(replace, field))
    assert main(["asymptotics", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and ("body.mass" in err or "shape.kind" in err)
