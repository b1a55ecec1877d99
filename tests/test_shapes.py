"""Shape classes: validation of bad input, normalisation, mesh files, lamina inertia, scenario tables."""

import math
import struct

import numpy as np
import pytest

from hydrosleigh.errors import ScenarioError, ShapeError
from hydrosleigh.io import read_mesh, shape_from_mapping
from hydrosleigh.shapes import (
    Circle,
    Ellipse,
    Ellipsoid,
    FourierCurve,
    Mesh,
    Naca4,
    Points,
    Polygon,
    Superellipse,
    lamina_inertia,
)

CUBE_VERTICES = [(x, y, z) for x in (-1.0, 1.0) for y in (-1.0, 1.0) for z in (-1.0, 1.0)]
# outward-oriented quads of the cube [-1, 1]^3 (vertex index = 4 x + 2 y + z with x, y, z in {0, 1})
CUBE_FACES = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]


def test_clockwise_polygon_is_normalised_to_counterclockwise():
    clockwise = [(0.0, 0.0), (0.0, 1.0), (1.0, 1.0), (1.0, 0.0)]
    polygon = Polygon(clockwise)
    assert polygon.vertices == tuple(clockwise[::-1])
    assert lamina_inertia(polygon).area == pytest.approx(1.0, rel=1e-14)  # positive: counterclockwise


@pytest.mark.parametrize(("vertices", "message"), [
    ([(0.0, 0.0), (1.0, 0.0)], "at least 3 vertices"),
    ([(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 0.0)], "repeated vertex: 3 repeats 0 .*do not repeat the first"),
    ([(0.0, 0.0), (1.0, 0.0), (1.0, 0.0), (0.0, 1.0)], "repeated vertex: 2 repeats 1"),
    ([(0.0, 0.0), (1.0, 1.0), (1.0, 0.0), (0.0, 1.0)], "self-intersecting"),  # a bow tie
    ([(0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (1.0, 0.0), (0.0, 2.0)], "self-intersecting"),  # touches itself
    ([(0.0, 0.0), (2.0, 0.0), (1.0, 0.0)], "self-intersecting|no area"),  # out and back: an open curve
    ([(0.0, 0.0), (1.0, 1.0), (2.0, 2.0)], "self-intersecting|no area"),  # collinear
    ([(0.0, 0.0), (1.0, float("nan")), (0.0, 1.0)], "finite"),
    ([(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)], "shape"),
])
def test_bad_polygons_are_rejected_with_a_clear_message(vertices, message):
    with pytest.raises(ShapeError, match=message):
        Polygon(vertices)


def test_a_long_simple_point_list_is_accepted():
    # 5000 vertices: the sweep-pruned crossing test makes this quick (0.15 s measured; not asserted)
    t = np.linspace(0.0, 2.0 * np.pi, 5000, endpoint=False)
    Points(np.column_stack([np.cos(t), 0.1 * np.sin(t) + 0.05 * np.sin(7 * t)]))


def test_bad_point_lists_are_rejected():
    with pytest.raises(ShapeError, match="at least 3 points"):
        Points([(0.0, 0.0), (1.0, 0.0)])
    with pytest.raises(ShapeError, match="self-intersecting"):
        Points([(0.0, 0.0), (1.0, 1.0), (1.0, 0.0), (0.0, 1.0)])
    with pytest.raises(ShapeError, match="repeats"):
        Points([(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (0.0, 0.0)])


@pytest.mark.parametrize(("factory", "message"), [
    (lambda: Ellipse((0.0, 0.0)), "at most one zero"),
    (lambda: Ellipse((-1.0, 1.0)), "semi_axes"),
    (lambda: Ellipse((float("nan"), 1.0)), "finite"),
    (lambda: Ellipse((1.0, 2.0, 3.0)), "shape"),
    (lambda: Circle(0.0), "radius must be positive"),
    (lambda: Superellipse((1.0, 0.0), 4.0), "positive"),
    (lambda: Superellipse((1.0, 1.0), 1.5), "exponent must be >= 2"),
    (lambda: Ellipsoid((1.0, 0.0, 0.0)), "at most one zero"),
    (lambda: Ellipsoid((1.0, 1.0, -1.0)), "semi_axes"),
    (lambda: Ellipsoid((1.0, 1.0, 1.0), rotation=np.diag([1.0, 1.0, -1.0])), "proper rotation"),
    (lambda: FourierCurve((0.5, 1.0)), "not positive everywhere"),
    (lambda: Naca4("24x2"), "four digits"),
    (lambda: Naca4("2400"), "zero thickness"),
    (lambda: Naca4("2012"), "camber and its position"),
    (lambda: Ellipse((2.0, 1.0), orientation="up"), "orientation must be a real number"),
])
def test_degenerate_parameters_are_rejected(factory, message):
    with pytest.raises(ShapeError, match=message):
        factory()


def test_flat_plate_has_a_closed_form_but_no_boundary():
    plate = Ellipse((1.0, 0.0))
    assert plate.is_flat
    with pytest.raises(ShapeError, match="flat plate"):
        plate.boundary()


def test_lamina_inertia_of_known_shapes():
    # tolerances: exact formulas, quadrature at round-off
    square = lamina_inertia(Polygon([(0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (0.0, 2.0)]), density=3.0)
    assert square.area == pytest.approx(4.0, rel=1e-14) and square.mass == pytest.approx(12.0, rel=1e-14)
    np.testing.assert_allclose(square.centroid, (1.0, 1.0), rtol=1e-14)
    assert square.moment_of_inertia == pytest.approx(3.0 * 2.0**4 / 6.0, rel=1e-13)  # s^4/6 per density
    ellipse = lamina_inertia(Ellipse((2.0, 1.0), (0.5, -1.0), 0.4))
    assert ellipse.area == pytest.approx(2.0 * math.pi, rel=1e-14)
    np.testing.assert_allclose(ellipse.centroid, (0.5, -1.0), atol=1e-14)
    assert ellipse.moment_of_inertia == pytest.approx(math.pi * 2.0 * (4.0 + 1.0) / 4.0, rel=1e-13)
    # NACA 0012, closed edge: area = 10 t int_0^1 y_t/(5t) dx = 1.2 (0.2969 2/3 - 0.126/2 - 0.3516/3
    # + 0.2843/4 - 0.1036/5) c^2
    naca = lamina_inertia(Naca4("0012", chord=2.0))
    exact = 1.2 * (0.2969 * 2 / 3 - 0.126 / 2 - 0.3516 / 3 + 0.2843 / 4 - 0.1036 / 5) * 4.0
    assert naca.area == pytest.approx(exact, rel=1e-12)


def test_naca_foil_geometry():
    foil = Naca4("2412", chord=2.0, center=(1.0, 0.5), orientation=0.0)
    segments = foil.boundary().segments
    assert len(segments) == 4  # broken at the trailing edge, the leading edge and the maximum camber
    trailing, leading = segments[0](np.array([0.0]))[0][0], segments[2](np.array([0.0]))[0][0]
    assert trailing == pytest.approx(2.0 + 0.5j, abs=1e-14)  # mid-chord at (1, 0.5), chord 2
    assert leading == pytest.approx(0.0 + 0.5j, abs=1e-14)
    assert segments[-1](np.array([1.0]))[0][0] == pytest.approx(trailing, abs=1e-14)  # closed edge


@pytest.mark.parametrize("shape", [
    Ellipse((2.0, 1.0), (0.3, 0.1), 0.5), Superellipse((1.0, 0.6), 3.0), FourierCurve((1.0, 0.1), (0.2,)),
    Points([(1.0, 0.0), (0.0, 1.0), (-1.0, 0.2), (0.0, -0.8)]), Naca4("4415", chord=1.5, orientation=0.3),
])
def test_boundary_derivatives_are_consistent(shape):
    boundary = shape.boundary()
    pieces = [boundary.evaluate] if hasattr(boundary, "evaluate") else list(boundary.segments)
    for piece in pieces:
        t, h = np.linspace(0.05, 0.95, 7), 1e-6
        _, dz, d2z = piece(t)
        # tolerance: central differences, O(h^2) ~ 1e-9 relative plus cancellation
        np.testing.assert_allclose((piece(t + h)[0] - piece(t - h)[0]) / (2 * h), dz, rtol=1e-6, atol=1e-7)
        np.testing.assert_allclose((piece(t + h)[1] - piece(t - h)[1]) / (2 * h), d2z, rtol=1e-5, atol=1e-5)


def test_mesh_validation():
    cube = Mesh(CUBE_VERTICES, CUBE_FACES)
    assert cube.volume == pytest.approx(8.0, rel=1e-14)
    inward = Mesh(CUBE_VERTICES, [face[::-1] for face in CUBE_FACES])
    assert inward.volume == pytest.approx(8.0, rel=1e-14)
    corners = inward.vertices[inward.faces]  # flipped outward: positive signed volume of the fan
    signed = np.einsum("ij,ij->i", corners[:, 0], np.cross(corners[:, 1], corners[:, 2])) + np.einsum(
        "ij,ij->i", corners[:, 0], np.cross(corners[:, 2], corners[:, 3]))
    assert signed.sum() / 6.0 == pytest.approx(8.0, rel=1e-14)
    # an inward triangle mesh (a tetrahedron) is flipped too, triangles keeping the [a, b, c, c] layout
    tetrahedron = Mesh([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)], [(0, 1, 2), (0, 3, 1), (1, 3, 2), (0, 2, 3)])
    assert tetrahedron.volume == pytest.approx(1.0 / 6.0, rel=1e-14)
    np.testing.assert_array_equal(tetrahedron.faces[:, 2], tetrahedron.faces[:, 3])
    with pytest.raises(ShapeError, match="closed surface.*belongs to 1 face"):
        Mesh(CUBE_VERTICES, CUBE_FACES[:-1])  # open: a missing face
    with pytest.raises(ShapeError, match="consistently oriented"):
        Mesh(CUBE_VERTICES, CUBE_FACES[:-1] + [CUBE_FACES[-1][::-1]])
    with pytest.raises(ShapeError, match="outside"):
        Mesh(CUBE_VERTICES, CUBE_FACES[:-1] + [(1, 5, 7, 8)])
    with pytest.raises(ShapeError, match="repeats a vertex"):
        Mesh(CUBE_VERTICES, CUBE_FACES[:-1] + [(1, 5, 5, 3)])


def _triangles():
    for face in CUBE_FACES:
        yield face[0], face[1], face[2]
        yield face[0], face[2], face[3]


def test_mesh_files(tmp_path):
    points = np.array(CUBE_VERTICES)
    ascii_stl = ["solid cube"]
    binary = bytearray(b"\0" * 80 + struct.pack("<I", 12))
    for tri in _triangles():
        ascii_stl += ["facet normal 0 0 0", "outer loop"] + [f"vertex {x} {y} {z}" for x, y, z in points[list(tri)]]
        ascii_stl += ["endloop", "endfacet"]
        binary += struct.pack("<12fH", 0, 0, 0, *points[list(tri)].ravel(), 0)
    (tmp_path / "cube.stl").write_text("\n".join(ascii_stl + ["endsolid cube"]))
    (tmp_path / "cube_binary.stl").write_bytes(bytes(binary))
    obj = [f"v {x} {y} {z}" for x, y, z in points] + [f"f {' '.join(str(i + 1) for i in f)}" for f in CUBE_FACES]
    (tmp_path / "cube.obj").write_text("\n".join(obj))
    for name in ("cube.stl", "cube_binary.stl", "cube.obj"):
        mesh = read_mesh(tmp_path / name)
        assert mesh.volume == pytest.approx(8.0, rel=1e-6)  # tolerance: float32 in binary STL
        assert mesh.vertices.shape == (8, 3)
    (tmp_path / "cube.ply").write_text("ply")
    with pytest.raises(ShapeError, match="unknown mesh format"):
        read_mesh(tmp_path / "cube.ply")
    (tmp_path / "open.obj").write_text("\n".join(obj[:-1]))
    with pytest.raises(ShapeError, match="closed"):
        read_mesh(tmp_path / "open.obj")


def test_ellipsoid_mesh_is_closed_and_close_in_volume():
    shape = Ellipsoid((2.0, 1.0, 0.5), (1.0, 0.0, 0.0))
    mesh = shape.to_mesh((24, 48))
    assert mesh.faces.shape == (24 * 48, 4)
    assert mesh.volume == pytest.approx(shape.volume, rel=1e-2)  # tolerance: inscribed polyhedron, O(h^2)


# ----------------------------------------------------------------------------------------------------------
# scenario tables


@pytest.mark.parametrize(("table", "cls"), [
    ({"kind": "circle", "radius": 1.0}, Circle),
    ({"kind": "superellipse", "semi_axes": [1, 2], "exponent": 4}, Superellipse),
    ({"kind": "fourier", "cosine": [1.0, 0.1], "sine": [0.05]}, FourierCurve),
    ({"kind": "polygon", "vertices": [[0, 0], [1, 0], [0, 1]]}, Polygon),
    ({"kind": "naca4", "code": "2412", "chord": 2.0}, Naca4),
    ({"kind": "points", "points": [[1, 0], [0, 1], [-1, 0], [0, -1]]}, Points),
    ({"kind": "ellipsoid", "semi_axes": [1, 2, 3], "rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}, Ellipsoid),
    ({"kind": "mesh", "vertices": CUBE_VERTICES, "faces": CUBE_FACES}, Mesh),
])
def test_every_kind_builds(table, cls):
    assert isinstance(shape_from_mapping(table), cls)


def test_ellipse_table_takes_blade_angle_or_orientation():
    shape = shape_from_mapping({"kind": "ellipse", "semi_axes": [2.0, 1.0], "blade_angle": 0.6})
    assert shape.orientation == -0.6
    assert shape_from_mapping({"kind": "ellipse", "semi_axes": [2.0, 1.0], "orientation": 0.6}).orientation == 0.6
    with pytest.raises(ScenarioError, match="shape.blade_angle: give blade_angle or orientation, not both"):
        shape_from_mapping({"kind": "ellipse", "semi_axes": [2.0, 1.0], "blade_angle": 0.6, "orientation": 0.1})


@pytest.mark.parametrize(("table", "field"), [
    ({"semi_axes": [1, 1]}, "shape.kind"),
    ({"kind": "blob"}, "shape.kind"),
    ({"kind": "circle", "radius": 1.0, "colour": "red"}, "shape.colour"),
    ({"kind": "circle"}, "shape.radius"),
    ({"kind": "circle", "radius": "1"}, "shape.radius"),
    ({"kind": "circle", "radius": True}, "shape.radius"),
    ({"kind": "circle", "radius": float("nan")}, "shape.radius"),
    ({"kind": "circle", "radius": -1.0}, "shape.radius"),
    ({"kind": "ellipse", "semi_axes": [1.0]}, "shape.semi_axes"),
    ({"kind": "ellipse", "semi_axes": [1.0, 1.0], "blade_angle": float("inf")}, "shape.blade_angle"),
    ({"kind": "polygon", "vertices": [[0, 0], [1, 1], [1, 0], [0, 1]]}, "shape.vertices"),
    ({"kind": "naca4", "code": 2412}, "shape.code"),
    ({"kind": "mesh"}, "shape.vertices"),
    ({"kind": "mesh", "vertices": CUBE_VERTICES, "faces": CUBE_FACES[:-1]}, "shape.faces"),
])
def test_bad_tables_name_the_field(table, field):
    with pytest.raises(ScenarioError) as info:
        shape_from_mapping(table)
    assert info.value.field == field
    assert str(info.value).startswith(f"{field}: ")


def test_mesh_table_path_is_relative_to_base_dir(tmp_path):
    obj = [f"v {x} {y} {z}" for x, y, z in CUBE_VERTICES] + [
        f"f {' '.join(str(i + 1) for i in f)}" for f in CUBE_FACES]
    (tmp_path / "cube.obj").write_text("\n".join(obj))
    mesh = shape_from_mapping({"kind": "mesh", "path": "cube.obj"}, base_dir=tmp_path)
    assert mesh.volume == pytest.approx(8.0)


def test_superellipse_extremes_are_clear_errors_or_finite():
    """n log10(A/B) > 250 would overflow r(t): refused; large but representable sizes stay finite."""
    import numpy as np
    import pytest

    from hydrosleigh import added_inertia, shapes
    from hydrosleigh.errors import ShapeError

    with pytest.raises(ShapeError, match="exponent"):
        shapes.Superellipse((1.0, 1e-300), 3.0)
    big = added_inertia(shapes.Superellipse((1e40, 0.5e40), 4.0)).matrix
    small = added_inertia(shapes.Superellipse((1.0, 0.5), 4.0)).matrix
    scale = np.diag([1e80, 1e40, 1e40])  # entries scale as L^(p_i + p_j), p = (2, 1, 1)
    scaled = scale @ small @ scale
    assert np.all(np.isfinite(big))
    assert np.allclose(np.diag(big), np.diag(scaled), rtol=1e-10)
