"""The package surface: public names of DESIGN.md and no heavy imports at `import hydrosleigh`."""

import os
import subprocess
import sys
from pathlib import Path

import hydrosleigh as hs


def test_public_names():
    for name in ("PlanarInertia", "EllipticSleigh", "RigidSleigh", "PlanarSleigh", "EPSSystem", "Trajectory",
                 "added_inertia", "shapes", "HydrosleighError", "__version__"):
        assert hasattr(hs, name), name
    assert issubclass(hs.HydrosleighError, ValueError)
    for error in (hs.InertiaError, hs.ConstraintError, hs.ShapeError, hs.ScenarioError):
        assert issubclass(error, hs.HydrosleighError)


def test_import_is_light_and_side_effect_free(tmp_path):
    code = ("import sys, os, hydrosleigh; "
            "heavy = [m for m in ('matplotlib', 'sympy', 'capytaine', 'dask', 'tqdm', 'pyarrow') if m in sys.modules]; "
            "print(heavy, os.listdir('.'))")
    # run elsewhere (to see that nothing is written), finding this very package
    env = dict(os.environ, PYTHONPATH=str(Path(hs.__file__).resolve().parents[1]))
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path, timeout=60,
                            env=env)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "[] []"


def test_python_dash_m_help():
    result = subprocess.run([sys.executable, "-m", "hydrosleigh", "--help"], capture_output=True, text=True,
                            timeout=60)
    assert result.returncode == 0
    for command in ("simulate", "asymptotics", "added-inertia", "figures", "animate", "report"):
        assert command in result.stdout
