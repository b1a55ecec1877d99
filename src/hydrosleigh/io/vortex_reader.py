"""The ``[[vortex]]`` tables of a sleigh scenario: point vortices around a circular bladed body."""

from __future__ import annotations

import numpy as np

from ..errors import HydrosleighError
from ..models.vortices import BladedCylinderWithVortices, PointVortex
from ..shapes import Circle
from . import schema
from .values import ValueReader, type_name

__all__ = ["read_vortices", "check_placement"]


def read_vortices(reader: ValueReader, data: dict, geometry):
    """``(body, vortices)`` for the scenario ``data``: the body's ``[shape]`` must be a circle whose centre is
    the body's centre of mass (the model of :mod:`hydrosleigh.models.vortices`); each vortex lies outside
    it. Errors name the vortex (``vortex[k].key``)."""
    tables = data["vortex"]
    if not isinstance(tables, list) or not all(isinstance(t, dict) for t in tables) or not tables:
        raise reader.error("vortex", "must be an array of tables, one [[vortex]] per vortex")
    allowed = schema.scenario_table("vortex").names
    for index, table in enumerate(tables):
        for key in table:
            if key not in allowed:
                raise reader.error(f"vortex[{index}].{key}", f"unknown key (allowed: {', '.join(allowed)})")
    shape = getattr(geometry, "shape", None)
    if not isinstance(shape, Circle):
        kind = "the total tensor [inertia]" if geometry is None else f"shape {type_name(shape)}"
        raise reader.error("vortex", f"point vortices need a circular body ([shape] kind = \"circle\"), not {kind}")
    if tuple(geometry.center_of_mass) != tuple(shape.center):
        raise reader.error("body.center_of_mass", "with [[vortex]] the centre of mass must be the circle's centre "
                           f"{list(shape.center)} (the model's assumption), got {list(geometry.center_of_mass)}")
    vortices = []
    for index, table in enumerate(tables):
        name = f"vortex[{index}]"
        position = reader.pair(table, name, "position")
        strength = reader.number(table, name, "strength")
        try:
            vortices.append(PointVortex(position, strength))
        except HydrosleighError as exc:
            raise reader.error(f"{name}.strength", str(exc)) from exc
    fluid = data.get("fluid", {})
    try:
        body = BladedCylinderWithVortices(
            radius=shape.radius, mass=geometry.mass, inertia=geometry.inertia,
            contact_point=(-shape.center[0], -shape.center[1]), density=geometry.density,
            circulation=reader.number(fluid, "fluid", "circulation", default=0.0))
    except HydrosleighError as exc:
        raise reader.error("body", str(exc)) from exc
    return body, tuple(vortices)


def check_placement(reader: ValueReader, body, vortices, initial) -> None:
    """Refuse a vortex inside or on the body at ``t = 0`` (the body's centre from the initial data)."""
    phi = initial.phi if initial is not None else 0.0
    contact = complex(initial.x, initial.y) if initial is not None else 0j
    centre = contact - complex(*body.contact_point) * np.exp(1j * phi)
    for index, vortex in enumerate(vortices):
        gap = abs(complex(*vortex.position) - centre) / body.radius - 1.0
        if gap <= body.min_gap:
            where = "inside the body" if gap < 0.0 else "on the body's boundary"
            position = [float(c) for c in vortex.position]
            raise reader.error(f"vortex[{index}].position", f"{position} is {where} at t = 0 "
                               f"(centre [{centre.real:g}, {centre.imag:g}], radius {body.radius:g})")
