"""``hydrosleigh warm-cache`` compiles (or loads) every kernel of the numba engine and says so in one line."""

import pytest

pytest.importorskip("numba", reason="numba (the [fast] extra) is not installed")

from hydrosleigh.cli import main  # noqa: E402
from hydrosleigh.kernels._jit import compiled  # noqa: E402
from hydrosleigh.kernels.limit_centres import limit_centre_rows  # noqa: E402
from hydrosleigh.sleigh.validation import tensor_field_rows  # noqa: E402


def test_warm_cache_compiles_the_engine_kernels(capsys):
    assert main(["warm-cache"]) == 0
    out = capsys.readouterr().out
    assert out.count("\n") == 1 and out.startswith("hydrosleigh warm-cache: the compiled kernels are in numba's cache")
    for kernel in (tensor_field_rows, limit_centre_rows):
        assert compiled(kernel).signatures, kernel.__name__


def test_cache_key_is_the_same_in_every_process():
    """The key of a kernel's compiled cache depends on its code only: not on the reference counts of its
    constants, which the compilation of other kernels raises (``marshal.dumps`` of the code, the earlier key,
    changed then, and a warmed cache missed in the next process)."""
    import subprocess
    import sys

    from hydrosleigh.kernels import _jit
    from hydrosleigh.kernels.drift_series import next_coefficient

    before = _jit._digest(next_coefficient)
    held = [list(next_coefficient.__code__.co_consts) for _ in range(3)]  # noqa: F841 (references, as numba holds)
    assert _jit._digest(next_coefficient) == before
    fresh = subprocess.run([sys.executable, "-c", "from hydrosleigh.kernels import _jit, drift_series as d; "
                            "print(_jit._digest(d.next_coefficient))"], capture_output=True, text=True, check=True)
    assert fresh.stdout.strip() == before
