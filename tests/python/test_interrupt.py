# Ctrl-C from Python: SIGINT during sim.run, carry.run or carry.sweep raises
# KeyboardInterrupt soon after, and what was written stays valid.
import json
import os
import signal
import subprocess
import sys
import textwrap
import time

import pandas as pd

import carry
from conftest import N6

# The child finds the same carry package, whatever its working folder.
ENV = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(carry.__file__)))


def interrupt(script, tmp_path, wait_for="started"):
    """Runs `script` in its own python3 and process group, sends SIGINT to the group as a
    terminal's Ctrl-C does once it prints `wait_for`; returns
    (return code, stderr, seconds from the signal to the exit)."""
    f = tmp_path / "script.py"
    f.write_text(textwrap.dedent(script))
    p = subprocess.Popen([sys.executable, str(f)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         env=ENV, cwd=tmp_path, start_new_session=True)
    assert p.stdout.readline().strip() == wait_for
    time.sleep(0.5)
    os.killpg(p.pid, signal.SIGINT)
    sent = time.monotonic()
    _, err = p.communicate(timeout=60)
    return p.returncode, err, time.monotonic() - sent


def test_ctrl_c_during_sim_run_raises_keyboard_interrupt(tmp_path):
    code, err, after = interrupt(f"""
        import carry
        sim = carry.Simulation(carry.load({str(N6)!r}, set={{"simulation.duration": 1.0e6}}))
        sim.step(10)
        print("started", flush=True)
        try:
            sim.run()
        except KeyboardInterrupt:
            t = sim.time
            sim.step(5)                        # it can step on where it stopped
            assert 0 < t < 1.0e6 and sim.steps == round(t / 0.002) + 5, (t, sim.steps)
            print("interrupted at", t, flush=True)
            raise
        """, tmp_path)
    assert code != 0 and "KeyboardInterrupt" in err, err
    assert after < 10, after  # a step is microseconds: the loop sees the flag at once


def test_ctrl_c_during_carry_run_leaves_its_outputs_valid(tmp_path):
    code, err, _ = interrupt(f"""
        import carry
        print("started", flush=True)
        carry.run(carry.load({str(N6)!r}, set={{"simulation.duration": 1.0e5}}), out="out")
        """, tmp_path)
    assert code != 0 and "KeyboardInterrupt" in err, err
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["interrupted"] is True and summary["completed"] is False
    rows = (tmp_path / "out" / "telemetry.csv").read_text().splitlines()
    assert len(rows) > 2 and all(r.count(",") == 46 for r in rows)  # whole rows only
    assert len(pd.read_csv(tmp_path / "out" / "telemetry.csv")) == len(rows) - 1


def test_ctrl_c_during_a_sweep_keeps_the_complete_runs_and_resumes(tmp_path):
    sweep = tmp_path / "long.yaml"
    # Runs of about 2 s each: the signal, 0.5 s in, comes while the first two run.
    sweep.write_text(f"base: {N6}\nset: {{simulation.duration: 2000}}\nseeds: 4\nmetrics: [final_drift]\n")
    code, err, after = interrupt(f"""
        import carry
        print("started", flush=True)
        carry.sweep({str(sweep)!r}, jobs=2, out="out")
        """, tmp_path)
    assert code != 0 and "KeyboardInterrupt" in err, err
    runs = sorted((tmp_path / "out" / "runs").iterdir())
    assert 0 < len(runs) < 4
    states = []
    for r in runs:
        s = json.loads((r / "summary.json").read_text())  # every summary written is whole
        states.append(s["interrupted"])
    assert True in states  # the runs going on when the signal came stopped and said so
    # The same call again resumes: the complete runs are not run again.
    res = carry.sweep(sweep, jobs=2, out=tmp_path / "out")
    assert res.complete == 4 and res.skipped == states.count(False)


def test_stepping_from_another_thread_leaves_sigint_to_python():
    # Only the main thread may set signal handlers: from another one, step() installs none
    # (carry asks Python's threading module which thread is its main one, once).
    import threading
    sim = carry.Simulation(carry.load(str(N6)))
    sim.step(5)  # on the main thread first, so that the answer is remembered
    before = signal.getsignal(signal.SIGINT)
    errors = []

    def worker():
        try:
            sim.step(100)
        except Exception as e:  # noqa: BLE001 - reported below
            errors.append(e)

    t = threading.Thread(target=worker)
    t.start()
    t.join()
    assert not errors, errors
    assert sim.steps == 105
    assert signal.getsignal(signal.SIGINT) is before
