from PIL import Image

from hydrosleigh.cli import main


def test_simulate_writes_trajectory_png(tmp_path):
    out = tmp_path / "out"
    assert main(["simulate", "--out", str(out)]) == 0
    with Image.open(out / "trajectory.png") as image:
        assert image.format == "PNG" and image.size[0] > 100
