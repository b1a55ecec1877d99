from hydrosleigh.cli import main
from hydrosleigh.report import fmt
from hydrosleigh.scenario import load_scenario


def test_report_builtin_example(tmp_path, capsys):
    target = tmp_path / "report.html"
    assert main(["report", "-o", str(target)]) == 0
    page = target.read_text(encoding="utf-8")
    asymptotics = load_scenario(None).asymptotics()
    assert fmt(asymptotics.radius) in page and fmt(asymptotics.center_distance) in page
    assert "built-in example" in page
    assert "bytes" in capsys.readouterr().out
    assert [p.name for p in tmp_path.iterdir()] == ["report.html"]


def test_report_without_initial_data(tmp_path):
    scenario = tmp_path / "s.toml"
    scenario.write_text("[inertia]\nJ = 5.0\nL1 = 1.5\nL2 = 0.9\nM = 6.1\nN = 14.2\nZ = 4.4\n")
    assert main(["report", str(scenario), "-o", str(tmp_path / "r.html")]) == 0
    assert "No initial data" in (tmp_path / "r.html").read_text(encoding="utf-8")


def test_output_is_a_directory(tmp_path, capsys):
    assert main(["report", "-o", str(tmp_path)]) == 2
    assert "is a directory" in capsys.readouterr().err
