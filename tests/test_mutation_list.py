"""The mutation list of tools/mutate.py stays in step with the code: each planted bug still applies.

(Running the mutants is the developers' check before resolving an issue that touches formulas; see the
README's development section. This test only keeps the list from drifting silently.)
"""

import importlib.util
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _mutate_module():
    spec = importlib.util.spec_from_file_location("mutate", ROOT / "tools" / "mutate.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_every_mutation_applies_exactly_once_and_names_existing_tests():
    mutate = _mutate_module()
    mutations = mutate.load()
    assert len({m["name"] for m in mutations}) == len(mutations)
    assert sum(m["name"].startswith("kernels-") for m in mutations) >= 15
    for mutation in mutations:
        assert mutate.check(mutation, ROOT) is None, mutate.check(mutation, ROOT)
        assert mutation["find"] != mutation["replace"], mutation["name"]
        for target in mutation["tests"]:
            assert (ROOT / target).exists(), f"{mutation['name']}: {target} does not exist"
