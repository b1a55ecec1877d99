"""The [drive] table, `simulate` of a driven scenario, and the `cycle` command; bad input exits 2 naming the field."""

import json

import numpy as np
import pytest

from hydrosleigh.cli import main
from hydrosleigh.io import scenario_from_mapping
from hydrosleigh.models.cycles import find_limit_cycle
from hydrosleigh.models.driven import DrivenSleigh
from hydrosleigh.models.laws import TimeLaw

SCENARIO = """
[inertia]
J = 0.65
L1 = 0.5
L2 = 0.0
M = 1.0
N = 1.0
Z = 0.0

[drive]
rotor_inertia = 0.1
torque = "sin(2*t)"
frequency = 2.0
losses = [0.2, 0.5]
"""


def _write(tmp_path, text, name="drive.toml"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return str(path)


def test_cycle_command_prints_the_cycle_of_the_library(tmp_path, capsys):
    path = _write(tmp_path, SCENARIO)
    assert main(["cycle", path, "--out", str(tmp_path / "out"), "--harmonics", "3", "--no-plot"]) == 0
    data = json.loads(capsys.readouterr().out)
    library = find_limit_cycle(DrivenSleigh([[0.65, 0, 0.5], [0, 1, 0], [0.5, 0, 1]], rotor_inertia=0.1,
                                            torque=TimeLaw.sine(1.0, 2.0), damping=[0.2, 0.5]))
    assert abs(data["mean_speed"] - library.mean_speed) < 1e-10
    assert data["stable"] and abs(data["period"] - np.pi) < 1e-14
    np.testing.assert_allclose(data["monodromy"], library.monodromy, atol=1e-9)
    assert max(abs(v) for v in data["balance_residuals"].values()) < 1e-8
    assert abs(data["harmonic_balance"]["error"]) < 1e-5
    assert json.loads((tmp_path / "out" / "cycle.json").read_text())["mean_speed"] == data["mean_speed"]


def test_amplitude_and_frequency_scale_the_law():
    base = {"inertia": {"J": 0.65, "L1": 0.5, "L2": 0.0, "M": 1.0, "N": 1.0, "Z": 0.0},
            "drive": {"rotor_inertia": 0.1, "torque": "sin(t)", "period": 2 * np.pi, "amplitude": 0.5,
                      "frequency_scale": 3.0, "losses": [0.2, 0.5]}}
    sleigh = scenario_from_mapping(base).drive.sleigh
    t = np.linspace(0.0, 4.0, 9)
    np.testing.assert_allclose(sleigh.input(t), 0.5 * np.sin(3.0 * t), rtol=1e-14)
    assert abs(sleigh.period - 2 * np.pi / 3.0) < 1e-14


def test_simulate_runs_a_driven_scenario_with_the_energy_account(tmp_path, capsys):
    path = _write(tmp_path, SCENARIO + "\n[initial]\nomega = 0.0\nv1 = 0.0\n\n[time]\nstart = 0.0\nstop = 10.0\n"
                  "samples = 51\n")
    assert main(["simulate", path, "--out", str(tmp_path / "sim"), "--no-plot"]) == 0
    summary = json.loads((tmp_path / "sim" / "summary.json").read_text())
    assert summary["energy_balance_error"] < 1e-8 and summary["dissipated"] > 0.0
    assert (tmp_path / "sim" / "trajectory.csv").read_text().splitlines()[0] == "t,omega,v1,phi,x,y"
    assert "driven" in capsys.readouterr().out


@pytest.mark.parametrize(("change", "field"), [
    ('torque = "__import__(\'os\').getcwd()"', "drive.torque"),
    ('torque = "sin(t"', "drive.torque"),
    ('torque = "t.real"', "drive.torque"),
    ('torque = "2**10000"', "drive.torque"),
    ("losses = [0.2, -0.5]", "drive.losses[1]"),
    ("losses = [0.2]", "drive.losses"),
    ("rotor_inertia = -0.1", "drive.rotor_inertia"),
    ("rotor_inertia = 2.0", "drive.rotor_inertia"),  # more than the locked J
    ("spin = 1.0", "drive.spin"),
    ('angle = "sin(t)"', "drive.angle"),  # with the torque
    ("period = 3.0", "drive.frequency"),  # with the frequency
])
def test_bad_drive_tables_exit_2_naming_the_field(tmp_path, capsys, change, field):
    key = change.split(" = ")[0]
    lines = [line for line in SCENARIO.splitlines() if not line.startswith(f"{key} =")] if key != "angle" else \
        SCENARIO.splitlines()
    text = "\n".join(lines).replace("[drive]", "[drive]\n" + change)
    assert main(["cycle", _write(tmp_path, text), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert field in err and len(err.strip().splitlines()) == 1, err


def test_cycle_refuses_a_non_periodic_input_or_no_drive(tmp_path, capsys):
    no_period = SCENARIO.replace("frequency = 2.0\n", "")
    assert main(["cycle", _write(tmp_path, no_period), "--out", str(tmp_path / "out")]) == 2
    assert "drive.period" in capsys.readouterr().err
    wrong = SCENARIO.replace("frequency = 2.0", "frequency = 3.0")  # the law is sin(2 t): period pi, not 2 pi / 3
    assert main(["cycle", _write(tmp_path, wrong), "--out", str(tmp_path / "out")]) == 2
    assert "drive.period" in capsys.readouterr().err
    no_drive = SCENARIO.split("[drive]")[0]
    assert main(["cycle", _write(tmp_path, no_drive), "--out", str(tmp_path / "out")]) == 2
    assert "drive" in capsys.readouterr().err


def test_sweep_over_input_amplitude_and_frequency(tmp_path):
    from hydrosleigh import sweep as sw

    _write(tmp_path, SCENARIO, "base.toml")
    spec = _write(tmp_path, 'base = "base.toml"\n\n[sweep]\nmode = "grid"\n\n[sweep.parameters]\n'
                  '"drive.amplitude" = { values = [0.5, 1.0] }\n"drive.frequency_scale" = { values = [1.0, 1.5] }\n',
                  "sweep.toml")
    sw.run_sweep(sw.load_sweep(spec), tmp_path / "out.csv", workers=1, progress=False)
    rows = sw.read_table(tmp_path / "out.csv")
    assert len(rows) == 4 and all(row["error"] in ("", None) for row in rows)
    for row in rows:  # each case against the library's shooting
        law = TimeLaw.sine(float(row["drive.amplitude"]), 2.0 * float(row["drive.frequency_scale"]))
        cycle = find_limit_cycle(DrivenSleigh([[0.65, 0, 0.5], [0, 1, 0], [0.5, 0, 1]], rotor_inertia=0.1,
                                              torque=law, damping=[0.2, 0.5]))
        assert abs(float(row["mean_speed"]) - cycle.mean_speed) < 1e-9
        assert row["cycle_stable"] in (True, "True", 1)

