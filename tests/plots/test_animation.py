import pytest
from PIL import Image

from hydrosleigh.errors import HydrosleighError, OptionalDependencyError
from hydrosleigh.plots import animate

SMALL = dict(frames=4, fps=5, dpi=30, size=2.5)


def test_gif_has_several_frames(motion, body, tmp_path):
    trajectory, asymptotics = motion
    target = animate(trajectory, asymptotics, body, tmp_path / "sleigh.gif", **SMALL)
    assert target == tmp_path / "sleigh.gif"
    with Image.open(target) as image:
        assert image.format == "GIF"
        assert image.n_frames == 4
        first = image.convert("RGB").tobytes()
        image.seek(3)
        assert image.convert("RGB").tobytes() != first  # the body moves
    assert [p.name for p in tmp_path.iterdir()] == ["sleigh.gif"]


def test_without_geometry_or_asymptotics(motion, tmp_path):
    trajectory, _ = motion
    with Image.open(animate(trajectory, path=tmp_path / "a.gif", **SMALL)) as image:
        assert image.n_frames > 1


def test_bad_suffix_and_frames(motion, tmp_path):
    trajectory, asymptotics = motion
    with pytest.raises(HydrosleighError, match=r"\.gif or \.mp4"):
        animate(trajectory, asymptotics, path=tmp_path / "a.avi", **SMALL)
    with pytest.raises(HydrosleighError, match="frames"):
        animate(trajectory, asymptotics, path=tmp_path / "a.gif", frames=1)
    assert list(tmp_path.iterdir()) == []


def test_mp4_without_ffmpeg_is_a_clear_error(motion, tmp_path, monkeypatch):
    from matplotlib import animation

    monkeypatch.setattr(animation.FFMpegWriter, "isAvailable", classmethod(lambda cls: False))
    trajectory, asymptotics = motion
    with pytest.raises(OptionalDependencyError, match="ffmpeg"):
        animate(trajectory, asymptotics, path=tmp_path / "a.mp4", **SMALL)
    assert list(tmp_path.iterdir()) == []


def test_mp4_with_ffmpeg(motion, body, tmp_path):
    from matplotlib import animation

    if not animation.FFMpegWriter.isAvailable():
        pytest.skip("ffmpeg is not installed (apt-get install ffmpeg)")
    trajectory, asymptotics = motion
    target = animate(trajectory, asymptotics, body, tmp_path / "a.mp4", **SMALL)
    assert target.stat().st_size > 0


def test_failure_leaves_the_old_file(motion, tmp_path, monkeypatch):
    from matplotlib import animation

    original = animation.PillowWriter.grab_frame
    calls = []

    def broken(self, *args, **kwargs):  # one good frame, then a failure
        calls.append(1)
        if len(calls) > 1:
            raise RuntimeError("disk full")
        return original(self, *args, **kwargs)

    monkeypatch.setattr(animation.PillowWriter, "grab_frame", broken)
    trajectory, _ = motion
    target = tmp_path / "a.gif"
    target.write_bytes(b"old")
    with pytest.raises(RuntimeError, match="disk full"):
        animate(trajectory, path=target, **SMALL)
    assert target.read_bytes() == b"old"
    assert [p.name for p in tmp_path.iterdir()] == ["a.gif"]


def test_creates_missing_parent_directories(motion, tmp_path):
    trajectory, _ = motion
    target = animate(trajectory, path=tmp_path / "new" / "dir" / "a.gif", **SMALL)
    assert target.is_file()
