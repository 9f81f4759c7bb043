# The Python examples (examples/python/) run as a user runs them, shortened, and write
# what they say they write.
import os
import subprocess
import sys

import carry
from conftest import ROOT

EXAMPLES = ROOT / "examples" / "python"
ENV = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(carry.__file__)))


def example(name, *args):
    p = subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)], cwd=ROOT, env=ENV,
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr
    return p.stdout


def is_png(path):
    return path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_step_and_plot(tmp_path):
    out = example("step_and_plot.py", tmp_path / "plot.png", 30)
    assert "wrote" in out and "60 states" in out
    assert is_png(tmp_path / "plot.png")


def test_drift_vs_team_size(tmp_path):
    # The shipped sweep with two seeds of 60 s instead of ten of 300 s.
    text = (ROOT / "assets" / "sweeps" / "drift_vs_team_size.yaml").read_text()
    short = tmp_path / "drift_vs_team_size.yaml"
    short.write_text(text.replace("base: ../scenarios/", f"base: {ROOT}/assets/scenarios/")
                     .replace("seeds: 10", "seeds: 2").replace("set:\n", "set:\n  simulation.duration: 60\n"))
    out = example("drift_vs_team_size.py", tmp_path / "drift.png", tmp_path / "sweep", short)
    assert is_png(tmp_path / "drift.png")
    assert (tmp_path / "sweep" / "results.csv").read_text().count("\n") == 15  # 7 team sizes x 2 seeds + header
    assert "robots.count" in out


def test_avoidance_law(tmp_path):
    out = example("avoidance_law.py", tmp_path, 60)
    lines = out.splitlines()
    assert lines[0].startswith("numpy_firas") and lines[1].startswith("firas")
    probe = subprocess.run(["ffprobe", "-v", "error", "-select_streams", "v:0", "-show_entries", "stream=codec_name",
                            "-of", "csv=p=0", tmp_path / "numpy_firas.mp4"], capture_output=True, text=True)
    assert probe.stdout.strip() == "h264"
