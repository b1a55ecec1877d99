import time

from PIL import Image

from hydrosleigh.cli import main

NAMES = ["fig1a_sleigh", "fig1b_sleigh", "fig2a_phase_portrait", "fig2b_path", "fig3a_classical",
         "fig3b_classical", "fig3c_classical"]


def test_figures_png_with_captions(tmp_path, capsys):
    out = tmp_path / "figs"
    started = time.perf_counter()
    assert main(["figures", "--out", str(out)]) == 0
    elapsed = time.perf_counter() - started
    print(f"hydrosleigh figures: {elapsed:.1f} s")  # must stay well under a minute; measured, not asserted
    assert sorted(p.name for p in out.iterdir()) == sorted([f"{n}.png" for n in NAMES] + ["captions.txt"])
    with Image.open(out / "fig2b_path.png") as image:
        assert image.format == "PNG"
    assert "wrote 7 figures" in capsys.readouterr().out
    assert "radius r = |L1/Z|" in (out / "captions.txt").read_text().replace("Radius", "radius")


def test_figures_svg_into_an_existing_directory(tmp_path):
    (tmp_path / "keep.txt").write_text("mine")
    assert main(["figures", "--out", str(tmp_path), "--format", "svg"]) == 0
    assert (tmp_path / "keep.txt").read_text() == "mine"
    assert (tmp_path / "fig2a_phase_portrait.svg").read_text().lstrip().startswith("<?xml")


def test_out_is_a_file(tmp_path, capsys):
    target = tmp_path / "file"
    target.write_text("x")
    assert main(["figures", "--out", str(target)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "not a directory" in err
