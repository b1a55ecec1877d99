"""The one schema of the input files: complete, consistent with the readers, renderable as a reference."""

from __future__ import annotations

import pytest

from hydrosleigh import shapes
from hydrosleigh.errors import ScenarioError
from hydrosleigh.io import load_scenario, scenario_from_mapping, schema

SLEIGH = {"inertia": {"J": 5.0, "L1": 1.5, "L2": 0.9, "M": 6.1, "N": 14.2, "Z": 4.4},
          "initial": {"omega": 0.3, "v1": -1.0}}


def test_every_table_has_unique_documented_keys():
    for _, tables in schema.iter_tables():
        for table in tables:
            assert table.meaning and len(set(table.names)) == len(table.names)
            assert all(key.meaning and key.type for key in table.keys), table.name


def test_shape_kinds_name_real_classes():
    for kind in schema.SHAPE_KINDS.values():
        cls = getattr(shapes, kind.class_name)
        assert (cls in shapes.PLANAR_SHAPES) == (kind.dimension == 2)


def test_defaults_are_what_the_reader_uses():
    scenario = scenario_from_mapping(SLEIGH)
    initial = schema.scenario_table("initial")
    for name in ("phi", "x", "y"):
        assert getattr(scenario.initial, name) == initial.key(name).default


@pytest.mark.parametrize("table", [t for t in schema.SCENARIO_TABLES if not t.open_keys])
def test_a_key_outside_the_schema_is_refused(table):
    data = {"system": {"algebra": "se2"}} if "system" in table.kinds and "inertia" not in table.kinds else {}
    data = {**SLEIGH, **data} if not data else data
    if table.array:  # [[name]]: a list of tables
        data[table.name] = [{"not_a_key": 1}]
    else:
        data[table.name] = {**data.get(table.name, {}), "not_a_key": 1}
    with pytest.raises(ScenarioError, match="not_a_key"):
        scenario_from_mapping(data)


def test_the_builtin_example_uses_schema_keys_only():
    data = load_scenario().data
    known = {t.name: set(t.names) for t in schema.SCENARIO_TABLES}
    for name, table in data.items():
        if name != "shape":
            assert set(table) <= known[name], name
    assert set(data["shape"]) <= {"kind", *schema.SHAPE_KINDS[data["shape"]["kind"]].names}
