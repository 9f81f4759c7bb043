# carry.run and carry.sweep do what `carry run` and `carry sweep` do.
import json
import shutil
import subprocess

import pandas as pd
import pytest

import carry
from conftest import N6, ROOT, carry_cli, read_json, without_timing


def test_run_writes_what_carry_run_writes(tmp_path):
    cli, py = tmp_path / "cli", tmp_path / "py"
    carry_cli("run", N6, "--set", "simulation.duration=15", "--out", cli)
    res = carry.run(carry.load(N6, set={"simulation.duration": 15}), out=py)
    assert without_timing(res.summary) == without_timing(read_json(cli / "summary.json"))
    assert without_timing(read_json(res.summary_path)) == without_timing(read_json(cli / "summary.json"))
    assert (py / "telemetry.csv").read_text() == (cli / "telemetry.csv").read_text()
    assert res.telemetry().shape == (151, 47)
    assert res.video_path is None and res.figure_paths == []


def test_run_refuses_another_runs_folder(tmp_path):
    carry.run(carry.load(N6, set={"simulation.duration": 1}), out=tmp_path)
    with pytest.raises(carry.InputError, match="another"):
        carry.run(carry.load(N6, set={"simulation.duration": 2}), out=tmp_path)
    carry.run(carry.load(N6, set={"simulation.duration": 2}), out=tmp_path, force=True)


def test_run_writes_an_mp4_and_figures(tmp_path):
    res = carry.run(str(N6), out=tmp_path, video=tmp_path / "run.mp4", size="640x360", speed=20, figures=True,
                    force=True)
    assert res.video_frames == 450  # 300 s at 30 frames per second of video, 20 s per second
    probe = subprocess.run(["ffprobe", "-v", "error", "-select_streams", "v:0", "-count_frames", "-show_entries",
                            "stream=codec_name,width,height,nb_read_frames", "-of", "json", res.video_path],
                           capture_output=True, text=True, check=True)
    stream = json.loads(probe.stdout)["streams"][0]
    assert (stream["codec_name"], stream["width"], stream["height"]) == ("h264", 640, 360)
    assert int(stream["nb_read_frames"]) == 450
    assert any(p.endswith(".png") for p in res.figure_paths)
    with pytest.raises(carry.InputError, match="ending in .mp4"):
        carry.run(str(N6), out=tmp_path, video=tmp_path / "run.avi", force=True)


def test_sweep_returns_results_csv_as_a_dataframe(tmp_path):
    sweep = ROOT / "tests" / "data" / "sweeps" / "small.yaml"
    carry_cli("sweep", sweep, "--out", tmp_path / "cli", "-j", "2")
    res = carry.sweep(sweep, jobs=2, out=tmp_path / "py")
    assert (res.ran, res.failed, res.complete, res.points) == (12, 0, 12, 12)
    assert (tmp_path / "py" / "results.csv").read_text() == (tmp_path / "cli" / "results.csv").read_text()
    assert (tmp_path / "py" / "aggregate.csv").read_text() == (tmp_path / "cli" / "aggregate.csv").read_text()
    assert res.results.equals(pd.read_csv(tmp_path / "cli" / "results.csv"))
    assert len(res.results) == 12 and "final_drift" in res.results.columns
    assert set(res.aggregate["metric"]) >= {"final_drift"}
    again = carry.sweep(sweep, jobs=2, out=tmp_path / "py")  # resumes: nothing left to run
    assert (again.ran, again.skipped) == (0, 12)
