import os
import re
import shutil
import subprocess
import time

import numpy as np
import pytest

import hydrosleigh as hs
from hydrosleigh.report import fmt, render_report, verify, write_report
from hydrosleigh.scenario import Initial

CHROMIUM = "/usr/bin/chromium"
BODY = hs.EllipticSleigh(semi_axes=(2.0, 1.0), mass=3.0, inertia=1.5, center_of_mass=(0.5, 0.3), blade_angle=0.6)
SLEIGH = hs.PlanarSleigh(BODY.total_inertia())
INITIAL = Initial(omega=0.3, v1=-1.0)
TIMES = np.linspace(-20.0, 20.0, 301)


@pytest.fixture(scope="module")
def page():
    return render_report(SLEIGH, INITIAL, TIMES, BODY, source="test")


def test_key_numbers_formulas_and_discrepancies(page):
    asymptotics = SLEIGH.asymptotics(0.3, -1.0)
    for value in (asymptotics.radius, asymptotics.center_distance, asymptotics.D, asymptotics.E, asymptotics.c1):
        assert fmt(value) in page
    assert f'id="value-radius">{fmt(asymptotics.radius)}<' in page
    assert "eq. (25)" in page and "eq. (18)" in page and "eq. (21)" in page and "E:" not in page
    assert "/8" in page and "−sE/D" in page  # the two documented discrepancies


def test_self_contained(page):
    assert page.startswith("<!DOCTYPE html>")
    assert not re.search(r"(?:src|href)\s*=\s*[\"'](?!data:)", page)  # no external resources
    assert "http://" not in page and "https://" not in page
    assert "<script" not in page
    assert page.count('src="data:image/png;base64,') == 4  # body diagram, phase portrait, path, time series


def test_verification_residuals_are_small():
    exact = SLEIGH.trajectory(0.3, -1.0, TIMES, method="exact")
    numeric = SLEIGH.trajectory(0.3, -1.0, TIMES, method="numeric")
    check = verify(exact, numeric)
    assert check.omega < 1e-7 and check.v1 < 1e-7 and check.phi < 1e-6 and check.position < 1e-6
    assert check.constraint_residual < 1e-9
    assert verify(exact, exact).position == 0.0


def test_without_initial_data():
    page = render_report(SLEIGH)
    assert "No initial data" in page and "data:image/png" not in page
    assert fmt(SLEIGH.asymptotics().center_distance) in page


def test_initial_data_need_times():
    with pytest.raises(hs.HydrosleighError, match="time grid"):
        render_report(SLEIGH, INITIAL)


def test_classical_sleigh_without_geometry():
    classical = hs.PlanarSleigh(hs.PlanarInertia(J=2.25, L1=1.0, L2=0.0, M=1.0, N=1.0, Z=0.0))
    page = render_report(classical, Initial(omega=1.0, v1=0.0), np.linspace(-10, 10, 101))
    assert fmt(1.5 * np.pi) in page  # the turning angle
    assert 'id="value-radius">undefined<' in page


def test_write_report_is_atomic(tmp_path):
    target = tmp_path / "report.html"
    target.write_text("old")
    assert write_report(target, SLEIGH, INITIAL, TIMES[::10], BODY) == target
    assert target.read_text(encoding="utf-8").startswith("<!DOCTYPE html>")
    assert [p.name for p in tmp_path.iterdir()] == ["report.html"]


def _chromium(*args, tmp_path):
    profile = tmp_path / "profile"
    command = [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
               "--disable-background-networking", "--disable-component-update", "--disable-sync",
               f"--user-data-dir={profile}", *args]
    return subprocess.run(command, capture_output=True, text=True, timeout=90, check=True)


@pytest.mark.skipif(not os.path.exists(CHROMIUM), reason="headless chromium not installed "
                    "(apt-get install -y chromium)")
def test_renders_in_headless_chromium(tmp_path, page):
    from PIL import Image, ImageStat

    html_path = tmp_path / "report.html"
    html_path.write_text(page, encoding="utf-8")
    url = html_path.as_uri()
    shot = tmp_path / "shot.png"
    started = time.perf_counter()
    _chromium(f"--screenshot={shot}", "--window-size=1200,3000", url, tmp_path=tmp_path)
    with Image.open(shot) as image:
        stats = ImageStat.Stat(image.convert("L"))
        assert image.size == (1200, 3000)
        assert stats.stddev[0] > 10.0  # not blank
    dom = _chromium("--dump-dom", url, tmp_path=tmp_path).stdout
    asymptotics = SLEIGH.asymptotics(0.3, -1.0)
    assert fmt(asymptotics.radius) in dom and fmt(asymptotics.center_distance) in dom
    assert dom.count("<img") == 4
    print(f"chromium: {time.perf_counter() - started:.1f} s")
    shutil.rmtree(tmp_path / "profile", ignore_errors=True)
