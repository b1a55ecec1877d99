import pytest
from PIL import Image

from hydrosleigh.cli import main


def test_animate_builtin_example(tmp_path, capsys):
    target = tmp_path / "sleigh.gif"
    assert main(["animate", "-o", str(target), "--frames", "3", "--dpi", "25"]) == 0
    with Image.open(target) as image:
        assert image.format == "GIF" and image.n_frames == 3
    assert "built-in example" in capsys.readouterr().out


@pytest.mark.parametrize(("args", "message"), [
    (["-o", "x.avi"], ".gif or .mp4"),
    (["--fps", "0"], "--fps"),
    (["--frames", "1"], "frames"),
    (["missing.toml"], "missing.toml"),
])
def test_bad_input_exits_2(tmp_path, capsys, args, message):
    args = [str(tmp_path / a) if a.endswith((".avi", ".toml")) else a for a in args]
    assert main(["animate", *args]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and message in err
    assert list(tmp_path.iterdir()) == []


def test_scenario_without_initial_data(tmp_path, capsys):
    scenario = tmp_path / "s.toml"
    scenario.write_text("[inertia]\nJ = 5.0\nL1 = 1.5\nL2 = 0.9\nM = 6.1\nN = 14.2\nZ = 4.4\n")
    assert main(["animate", str(scenario), "-o", str(tmp_path / "a.gif")]) == 2
    assert "initial" in capsys.readouterr().err
