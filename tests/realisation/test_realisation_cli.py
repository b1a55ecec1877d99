"""Item 5 of issue 12: the [blade] table, `simulate` with each realisation, `compare`, bad input."""

import json

import numpy as np
import pytest
from realisation_common import HYDRO

import hydrosleigh as hs
from hydrosleigh.cli import main

from hydro_testing import TENSOR_SCENARIO

BASE = TENSOR_SCENARIO + """[time]
start = 0.0
stop = 6.0
samples = 61
"""


def write(tmp_path, text, name="scenario.toml"):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def test_simulate_friction_writes_the_model_trajectory(tmp_path):
    scenario = write(tmp_path, BASE + '\n[blade]\nmodel = "friction"\nfriction = 50.0\n')
    assert main(["simulate", scenario, "--out", str(tmp_path / "out"), "--no-plot"]) == 0
    lines = (tmp_path / "out" / "trajectory.csv").read_text().splitlines()
    assert lines[0] == "t,omega,v1,v2,phi,x,y,energy"
    table = np.loadtxt(tmp_path / "out" / "trajectory.csv", delimiter=",", skiprows=1)
    t = np.linspace(0.0, 6.0, 61)
    direct = hs.FrictionSleigh(HYDRO, friction=50.0).trajectory(0.3, -1.0, t, method="LSODA")
    np.testing.assert_allclose(table[:, 1:8], np.column_stack([direct.xi, direct.phi, direct.position,
                                                                direct.energy]), rtol=0, atol=1e-12)
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["blade"]["model"] == "friction" and summary["blade"]["friction"] == 50.0
    assert summary["blade"]["energy_lost"] == pytest.approx(direct.energy[0] - direct.energy[-1], rel=1e-12)


def test_simulate_vakonomic_and_ideal_default(tmp_path):
    scenario = write(tmp_path, BASE + '\n[blade]\nmodel = "vakonomic"\n')
    assert main(["simulate", scenario, "--out", str(tmp_path / "vak"), "--no-plot"]) == 0
    table = np.loadtxt(tmp_path / "vak" / "trajectory.csv", delimiter=",", skiprows=1)
    direct = hs.VakonomicSleigh(HYDRO).trajectory(0.3, -1.0, np.linspace(0.0, 6.0, 61))
    np.testing.assert_allclose(table[:, 5:7], direct.position, atol=1e-12)
    ideal = write(tmp_path, BASE + '\n[blade]\nmodel = "ideal"\n', "ideal.toml")
    assert main(["simulate", ideal, "--out", str(tmp_path / "ideal"), "--no-plot"]) == 0
    assert (tmp_path / "ideal" / "trajectory.csv").read_text().splitlines()[0] == "t,omega,v1,phi,x,y"


def test_compare_writes_differences_and_a_figure(tmp_path):
    scenario = write(tmp_path, BASE)
    assert main(["compare", scenario, "--friction", "200", "--out", str(tmp_path / "cmp")]) == 0
    assert (tmp_path / "cmp" / "compare.png").stat().st_size > 10_000
    header = (tmp_path / "cmp" / "differences.csv").read_text().splitlines()[0].split(",")
    table = np.loadtxt(tmp_path / "cmp" / "differences.csv", delimiter=",", skiprows=1)
    t = np.linspace(0.0, 6.0, 61)
    ideal = hs.PlanarSleigh(HYDRO).trajectory(0.3, -1.0, t)
    friction = hs.FrictionSleigh(HYDRO, friction=200.0).trajectory(0.3, -1.0, t, method="LSODA")
    vakonomic = hs.VakonomicSleigh(HYDRO).trajectory(0.3, -1.0, t)
    column = {name: table[:, i] for i, name in enumerate(header)}
    np.testing.assert_allclose(column["friction_distance"], np.hypot(friction.x - ideal.x, friction.y - ideal.y),
                               atol=1e-12)
    np.testing.assert_allclose(column["vakonomic_dv1"], vakonomic.v1 - ideal.v1, atol=1e-12)
    np.testing.assert_allclose(column["friction_v2"], friction.v2, atol=1e-12)


@pytest.mark.parametrize(("blade", "field"), [
    ('model = "friction"\nfriction = -1.0', "blade.friction"),
    ('model = "friction"\nfriction = nan', "blade.friction"),
    ('model = "friction"\nfriction = inf', "blade.friction"),
    ('model = "friction"', "blade.friction"),
    ('model = "ideal"\nfriction = 3.0', "blade.friction"),
    ('model = "sticky"', "blade.model"),
    ('model = "friction"\nfriction = 1.0\ncolour = 2', "blade.colour"),
])
def test_bad_blades_exit_2_naming_the_field(tmp_path, capsys, blade, field):
    scenario = write(tmp_path, BASE + "\n[blade]\n" + blade + "\n")
    assert main(["simulate", scenario, "--out", str(tmp_path / "out"), "--no-plot"]) == 2
    assert field in capsys.readouterr().err


def test_friction_needs_a_blade_and_forward_times(tmp_path, capsys):
    system = write(tmp_path, """
[system]
algebra = "se2"
inertia = [[5, -0.9, 1.5], [-0.9, 6.1, 4.4], [1.5, 4.4, 14.2]]

[initial]
velocity = [0.3, -1.0, 0.0]

[time]
start = 0.0
stop = 1.0
samples = 3

[blade]
model = "friction"
friction = 2.0
""", "system.toml")
    assert main(["simulate", system, "--out", str(tmp_path / "out"), "--no-plot"]) == 2
    assert "blade" in capsys.readouterr().err
    assert main(["compare", system, "--out", str(tmp_path / "out"), "--no-plot"]) == 2
    backwards = write(tmp_path, BASE.replace("start = 0.0", "start = -1.0") + '\n[blade]\nmodel = "friction"\n'
                      'friction = 2.0\n', "back.toml")
    assert main(["simulate", backwards, "--out", str(tmp_path / "out"), "--no-plot"]) == 2
    assert "time.start" in capsys.readouterr().err
    assert main(["compare", write(tmp_path, BASE, "c.toml"), "--friction", "-2", "--no-plot",
                 "--out", str(tmp_path / "out")]) == 2
    assert "--friction" in capsys.readouterr().err


def test_friction_as_a_sweep_axis(tmp_path):
    import csv

    sweep = tmp_path / "sweep.toml"
    sweep.write_text(BASE + '\n[blade]\nmodel = "friction"\nfriction = 1.0\n\n[sweep]\nmode = "grid"\n\n'
                     '[sweep.parameters]\n"blade.friction" = { values = [30.0, 300.0] }\n')
    assert main(["sweep", str(sweep), "--workers", "1"]) == 0
    with open(tmp_path / "sweep.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert list(rows[0])[-3:] == ["blade_energy_lost", "blade_max_deviation", "error"]
    t = np.linspace(0.0, 6.0, 61)
    ideal = hs.PlanarSleigh(HYDRO).trajectory(0.3, -1.0, t)
    for row in rows:
        chi = float(row["blade.friction"])
        direct = hs.FrictionSleigh(HYDRO, friction=chi).trajectory(0.3, -1.0, t, method="LSODA")
        assert row["error"] == ""
        assert float(row["blade_energy_lost"]) == pytest.approx(direct.energy[0] - direct.energy[-1], rel=1e-10)
        assert float(row["blade_max_deviation"]) == pytest.approx(
            np.max(np.hypot(direct.x - ideal.x, direct.y - ideal.y)), rel=1e-10)


@pytest.mark.parametrize("extra", ['[fluid]\ncirculation = 0.5\n',
                                   '[drive]\nrotor_inertia = 1.0\ntorque = "0.2"\nperiod = 1.0\n'])
def test_non_ideal_blades_refuse_circulation_and_drive(tmp_path, capsys, extra):
    scenario = write(tmp_path, BASE + extra + '\n[blade]\nmodel = "vakonomic"\n')
    assert main(["simulate", scenario, "--out", str(tmp_path / "out"), "--no-plot"]) == 2
    assert "blade.model" in capsys.readouterr().err
    ideal = write(tmp_path, BASE + extra, "ideal.toml")
    assert main(["compare", ideal, "--out", str(tmp_path / "out"), "--no-plot"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "compare takes" in err
