"""Circulation as a sweep axis: the rows carry the data of the motion with circulation (equal to the
single-case asymptotics); the fields of the sleigh without circulation that do not apply are nan."""

import csv
import math

from hydrosleigh import sweep as sw
from hydrosleigh.io import load_scenario

BASE = ("[inertia]\nJ = 5.0\nL1 = 1.5\nL2 = 0.9\nM = 6.1\nN = 14.2\nZ = 4.4\nconformal_center = [0.6, 0.2]\n"
        "[fluid]\ncirculation = 1.0\n[initial]\nomega = 0.3\nv1 = -1.0\n")
SWEEP = ('base = "base.toml"\n[sweep]\nmode = "grid"\nchunk_size = 3\n[sweep.parameters]\n'
         '"fluid.circulation" = { values = [0.0, 0.5, 40.0] }\n')


def test_sweep_over_circulation(tmp_path):
    (tmp_path / "base.toml").write_text(BASE)
    (tmp_path / "sweep.toml").write_text(SWEEP)
    sw.run_sweep(sw.load_sweep(tmp_path / "sweep.toml"), tmp_path / "out.csv", workers=1, progress=False)
    with open(tmp_path / "out.csv", newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    assert [row["motion"] for row in rows] == ["asymptotic", "asymptotic", "periodic"]
    for row, gamma in zip(rows, (0.0, 0.5, 40.0), strict=True):
        assert row["error"] == ""
        (tmp_path / "one.toml").write_text(BASE.replace("circulation = 1.0", f"circulation = {gamma}"))
        single = load_scenario(tmp_path / "one.toml").asymptotics()
        for key in ("critical_energy", "period", "rotation_per_period", "past_radius", "future_radius"):
            value = getattr(single, key)
            if value is None:
                assert row[key] in ("", "nan")
            else:
                assert math.isclose(float(row[key]), value, rel_tol=1e-12)
        if gamma != 0.0:
            assert row["radius"] in ("", "nan") and row["settle_time"] in ("", "nan")
        else:
            assert float(row["radius"]) == single.radius
