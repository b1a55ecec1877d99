"""Scenario files: geometry of any shape, [system] scenarios from geometry, and their errors."""

import textwrap

import numpy as np
import pytest

from hydrosleigh import RigidSleigh, shapes
from hydrosleigh.errors import ScenarioError, ShapeError
from hydrosleigh.inertia import spatial_rigid_inertia
from hydrosleigh.inertia.added import added_inertia
from hydrosleigh.inertia.rigid import planar_rigid_inertia
from hydrosleigh.scenario import SystemScenario, load_scenario

POLYGON = """
[fluid]
density = 1.3
[body]
mass = 2.0
inertia = 1.0
center_of_mass = [0.4, 0.1]
[shape]
kind = "polygon"
vertices = [[-1.0, -0.3], [1.5, -0.5], [1.2, 0.6], [-0.8, 0.4]]
[initial]
omega = 0.5
v1 = 1.0
"""

ELLIPSOID_SYSTEM = """
[system]
algebra = "se3"
constraints = [[0, 0, 0, 0, 0, 1]]
[body]
mass = 2.0
inertia = [[1.0, 0, 0], [0, 2.0, 0], [0, 0, 2.5]]
center_of_mass = [0.2, 0.0, 0.0]
[shape]
kind = "ellipsoid"
semi_axes = [2.0, 1.0, 0.5]
[fluid]
density = 1.1
[initial]
velocity = [0.1, 0.2, 0.3, 1.0, 0.5, 0.0]
[time]
start = 0
stop = 5
samples = 6
"""


def write(tmp_path, text):
    path = tmp_path / "s.toml"
    path.write_text(textwrap.dedent(text))
    return path


def test_polygon_scenario_is_body_plus_added_inertia(tmp_path):
    scenario = load_scenario(write(tmp_path, POLYGON))
    polygon = shapes.Polygon([[-1.0, -0.3], [1.5, -0.5], [1.2, 0.6], [-0.8, 0.4]])
    expected = planar_rigid_inertia(2.0, 1.0, (0.4, 0.1)) + added_inertia(polygon, density=1.3).matrix
    assert np.allclose(scenario.inertia.matrix, expected, rtol=1e-12)
    assert isinstance(scenario.geometry, RigidSleigh)
    traj = scenario.trajectory()
    assert traj.t.size == 1001 and np.all(np.isfinite(traj.x))


def test_default_time_grid_spans_the_transition(tmp_path):
    scenario = load_scenario(write(tmp_path, POLYGON))
    sol = scenario.sleigh.solution(0.5, 1.0)
    assert np.isclose(scenario.times[0], sol.time_shift - 12 / sol.A)
    assert np.isclose(scenario.times[-1], sol.time_shift + 12 / sol.A)


def test_system_scenario_from_ellipsoid_geometry(tmp_path):
    scenario = load_scenario(write(tmp_path, ELLIPSOID_SYSTEM))
    assert isinstance(scenario, SystemScenario)
    ellipsoid = shapes.Ellipsoid(semi_axes=(2.0, 1.0, 0.5))
    expected = (spatial_rigid_inertia(2.0, np.diag([1.0, 2.0, 2.5]), [0.2, 0.0, 0.0])
                + added_inertia(ellipsoid, density=1.1).matrix)
    assert np.allclose(scenario.system.inertia, expected, rtol=1e-12)
    traj = scenario.trajectory()
    assert traj.max_constraint_residual < 1e-12


def test_planar_sleigh_rejects_a_3d_shape(tmp_path):
    text = POLYGON.replace('kind = "polygon"\nvertices = [[-1.0, -0.3], [1.5, -0.5], [1.2, 0.6], [-0.8, 0.4]]',
                           'kind = "ellipsoid"\nsemi_axes = [2.0, 1.0, 0.5]')
    with pytest.raises(ScenarioError, match=r"shape.kind.*2D shape"):
        load_scenario(write(tmp_path, text))
    with pytest.raises(ShapeError, match="2D shape"):
        RigidSleigh(1.0, 1.0, shape=shapes.Ellipsoid(semi_axes=(1.0, 1.0, 1.0)))


def test_system_rejects_planar_shape_and_double_inertia(tmp_path):
    text = ELLIPSOID_SYSTEM.replace('kind = "ellipsoid"\nsemi_axes = [2.0, 1.0, 0.5]', 'kind = "circle"\nradius = 1.0')
    with pytest.raises(ScenarioError, match="3D shape"):
        load_scenario(write(tmp_path, text))
    text = ELLIPSOID_SYSTEM.replace('algebra = "se3"', 'algebra = "se3"\ninertia = [[1]]')
    with pytest.raises(ScenarioError, match="either system.inertia"):
        load_scenario(write(tmp_path, text))


def test_shape_errors_name_the_field(tmp_path):
    text = POLYGON.replace("vertices = [[-1.0, -0.3], [1.5, -0.5], [1.2, 0.6], [-0.8, 0.4]]",
                           "vertices = [[0, 0], [1, 1], [1, 0], [0, 1]]")
    with pytest.raises(ScenarioError, match=r"s.toml: shape.vertices"):
        load_scenario(write(tmp_path, text))
    text = POLYGON.replace("kind = \"polygon\"", "kind = \"polygon\"\ncolour = \"red\"")
    with pytest.raises(ScenarioError, match=r"shape.colour"):
        load_scenario(write(tmp_path, text))


def test_builtin_example():
    scenario = load_scenario(None)
    assert scenario.source == "built-in example" and scenario.inertia.Z != 0.0
    assert scenario.times.size == 1001
