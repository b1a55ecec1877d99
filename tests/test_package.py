"""The package surface: public names of DESIGN.md and no heavy imports at `import hydrosleigh`."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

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


def _fresh(code: str) -> str:
    env = dict(os.environ, PYTHONPATH=str(Path(hs.__file__).resolve().parents[1]))
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, env=env)
    assert result.returncode == 0, result.stderr
    return result.stdout.strip()


def test_submodules_are_lazy_attributes():
    """`import hydrosleigh as hs; hs.batch` works without `import hydrosleigh.batch`, and only then loads it."""
    code = ("import sys, hydrosleigh as hs; names = ('batch', 'batch_eps', 'scenario', 'sweep', 'plots'); "
            "before = [f'hydrosleigh.{n}' in sys.modules for n in names]; "
            "mods = [getattr(hs, n).__name__ for n in names]; "
            "print(before, mods, hs.added_inertia.__name__, hs.FrictionSleigh.__name__)")
    out = _fresh(code)
    assert out.startswith("[False, False, False, False, False]"), out
    for name in ("batch", "batch_eps", "scenario", "sweep", "plots"):
        assert f"'hydrosleigh.{name}'" in out
    assert out.endswith("added_inertia FrictionSleigh")
    assert {"EPSSystem", "added_inertia"} <= set(dir(hs))
    with pytest.raises(AttributeError, match="no attribute 'nonexistent'"):
        hs.nonexistent  # noqa: B018


def test_import_does_not_load_the_integrators():
    """scipy.integrate is imported when an integration runs, not by `import hydrosleigh`."""
    assert _fresh("import sys, hydrosleigh; print('scipy.integrate' in sys.modules)") == "False"


def _public_modules():
    import importlib
    import pkgutil

    for info in pkgutil.walk_packages(hs.__path__, "hydrosleigh."):
        if not any(part.startswith("_") for part in info.name.split(".")[1:]):
            yield importlib.import_module(info.name)


def test_every_public_module_defines_all():
    """Every public module says what it exports, and exports only names it has."""
    missing = [m.__name__ for m in _public_modules() if not isinstance(getattr(m, "__all__", None), list | tuple)]
    assert not missing, f"modules without __all__: {missing}"
    for module in [hs, *_public_modules()]:
        absent = [name for name in module.__all__ if not hasattr(module, name)]
        assert not absent, f"{module.__name__}.__all__ names {absent}"
