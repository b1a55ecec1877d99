"""``hydrosleigh added-inertia``: output, JSON, --about, --density, and bad input (exit 2, one line)."""

import json
import math

import numpy as np
import pytest

from hydrosleigh.cli import main

ELLIPSE = """
[shape]
kind = "ellipse"
semi_axes = [2.0, 1.0]
blade_angle = 0.6

[fluid]
density = 2.0
"""

SQUARE = """
[shape]
kind = "polygon"
vertices = [[-1, -1], [1, -1], [1, 1], [-1, 1]]
"""


def write(tmp_path, text, name="shape.toml"):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def test_prints_a_labelled_tensor(tmp_path, capsys):
    assert main(["added-inertia", write(tmp_path, SQUARE)]) == 0
    out = capsys.readouterr().out
    assert "boundary-integral" in out and "omega" in out and "v1" in out and "v2" in out
    row = next(line for line in out.splitlines() if line.strip().startswith("v1"))
    assert float(row.split()[2]) == pytest.approx(4.7537584609, rel=1e-8)  # tolerance: solver's 1e-10


def test_json_with_density_from_the_file(tmp_path, capsys):
    assert main(["added-inertia", write(tmp_path, ELLIPSE), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["method"] == "closed-form" and data["labels"] == ["omega", "v1", "v2"]
    theta = 0.6
    z = 2.0 * math.pi * (4.0 - 1.0) / 2.0 * math.sin(2.0 * theta)  # the paper's Z, density 2
    assert data["matrix"][1][2] == pytest.approx(z, rel=1e-14)  # tolerance: round-off
    assert data["matrix"][0][0] == pytest.approx(2.0 * math.pi * 9.0 / 8.0, rel=1e-14)


def test_about_and_density_override(tmp_path, capsys):
    path = write(tmp_path, ELLIPSE)
    assert main(["added-inertia", path, "--json", "--density", "1.0"]) == 0
    origin = np.array(json.loads(capsys.readouterr().out)["matrix"])
    assert main(["added-inertia", path, "--json", "--density", "1.0", "--about", "1", "0"]) == 0
    moved = np.array(json.loads(capsys.readouterr().out)["matrix"])
    # about (1, 0): J' = J - 2 * 1 * L1 + N, with L1 = I[0, 2] = 0 for the centred ellipse; tolerance round-off
    assert moved[0, 0] == pytest.approx(origin[0, 0] + origin[2, 2], rel=1e-14)


def test_spatial_shape(tmp_path, capsys):
    text = '[shape]\nkind = "ellipsoid"\nsemi_axes = [1.0, 1.0, 1.0]\ncenter = [0.0, 0.0, 2.0]\n'
    assert main(["added-inertia", write(tmp_path, text), "--json", "--about", "0", "0", "2"]) == 0
    data = json.loads(capsys.readouterr().out)
    np.testing.assert_allclose(np.diag(data["matrix"]), [0, 0, 0] + [2.0 * math.pi / 3.0] * 3, atol=1e-14)


@pytest.mark.parametrize(("text", "args", "message"), [
    ("[shape\nkind = 1", [], "malformed TOML"),
    ('[shape]\nkind = "circle"\nradius = 1.0\n[body]\nmass = 1.0\n', [], "body: unknown table"),
    ('[shape]\nkind = "circle"\nradius = -1.0\n', [], "shape.radius"),
    ('[shape]\nkind = "polygon"\nvertices = [[0, 0], [1, 1], [1, 0], [0, 1]]\n', [], "self-intersecting"),
    ('[shape]\nkind = "polygon"\nvertices = [[0, 0], [1, 0]]\n', [], "at least 3 vertices"),
    ('[shape]\nkind = "circle"\nradius = nan\n', [], "shape.radius"),
    ('[shape]\nkind = "circle"\nradius = 1.0\n[fluid]\ndensity = -1.0\n', [], "fluid.density"),
    ('[shape]\nkind = "circle"\nradius = 1.0\n[fluid]\nviscosity = 1.0\n', [], "fluid.viscosity"),
    ('[fluid]\ndensity = 1.0\n', [], "shape: missing"),
    ('[shape]\nkind = "circle"\nradius = 1.0\n', ["--about", "1", "2", "3"], "--about needs 2 numbers"),
    ('[shape]\nkind = "circle"\nradius = 1.0\n', ["--density", "nan"], "--density"),
    ('[shape]\nkind = "mesh"\npath = "missing.stl"\n', [], "no such file"),
])
def test_bad_input_exits_2_with_one_line(tmp_path, capsys, text, args, message):
    assert main(["added-inertia", write(tmp_path, text), *args]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1 and "Traceback" not in err


def test_missing_file_exits_2(tmp_path, capsys):
    assert main(["added-inertia", str(tmp_path / "nope.toml")]) == 2
    assert "no such file" in capsys.readouterr().err


def test_mesh_file_relative_to_the_shape_file(tmp_path, capsys):
    pytest.importorskip("capytaine", reason="Capytaine (the [bem3d] extra) is not installed")
    corners = [(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
    faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    obj = [f"v {x} {y} {z}" for x, y, z in corners] + [f"f {' '.join(str(i + 1) for i in f)}" for f in faces]
    (tmp_path / "meshes").mkdir()
    (tmp_path / "meshes" / "cube.obj").write_text("\n".join(obj))
    path = write(tmp_path, '[shape]\nkind = "mesh"\npath = "meshes/cube.obj"\n')
    assert main(["added-inertia", path, "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["method"] == "capytaine" and data["nodes"] == 6
    # a cube on six panels (one collocation point per face) is far too coarse for accuracy, but its symmetry is
    # exact: equal translational terms (tolerance 1e-8); the face centres do not move normally under rotation
    matrix = np.array(data["matrix"])
    np.testing.assert_allclose(np.diag(matrix)[3:], matrix[3, 3], rtol=1e-8)
    assert matrix[3, 3] > 0.0 and np.all(np.linalg.eigvalsh(matrix) > -1e-12)
