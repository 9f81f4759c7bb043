# carry.Simulation: stepping from Python gives what `carry run` writes, the state in NumPy
# arrays, observers, and no object that outlives what it reads.
import gc

import numpy as np
import pandas as pd
import pytest

import carry
from conftest import N6, carry_cli, read_json, without_timing


def test_summary_and_telemetry_are_what_carry_run_writes(tmp_path):
    carry_cli("run", N6, "--set", "simulation.duration=20", "--out", tmp_path)
    sim = carry.Simulation(carry.load(N6, set={"simulation.duration": 20}))
    assert sim.run() is False and sim.finished
    assert without_timing(sim.summary()) == without_timing(read_json(tmp_path / "summary.json"))

    csv = pd.read_csv(tmp_path / "telemetry.csv")
    df = sim.telemetry()
    assert list(df.columns) == list(csv.columns)
    assert df.shape == csv.shape == (201, 11 + 6 * 6)
    # The CSV holds each value as the shortest text of its float; the DataFrame the double.
    np.testing.assert_allclose(df.to_numpy(), csv.to_numpy(), rtol=2e-7, atol=1e-30)


def test_state_agrees_with_the_last_telemetry_row():
    sim = carry.Simulation(carry.load(N6, set={"simulation.duration": 5, "outputs.telemetry_interval": 0}))
    sim.run()
    st, row = sim.state, sim.telemetry().iloc[-1]
    assert st.time == pytest.approx(5.0) and st.time == row["t"]
    assert st.steps == sim.steps == 2500
    assert np.array_equal(st.com, [row["x"], row["y"]])
    assert np.array_equal(st.com_velocity, [row["vx"], row["vy"]])
    assert np.array_equal(st.sigma, [row["sigma_x"], row["sigma_y"]])
    for i in range(6):
        r = f"r{i + 1}_"
        assert np.array_equal(st.forces[i], [row[r + "ux"], row[r + "uy"]])
        assert np.array_equal(st.estimates[i], [row[r + k] for k in ("m", "afx", "afy", "av")])
    assert st.positions.shape == st.velocities.shape == (6, 2)
    assert st.attached.all() and not st.failed.any()
    assert st.mode_names == ["off"] * 6
    # The system's centre of mass is the robots' and the payload's, weighted by mass.
    sc = sim.scenario.to_dict()
    m_p, m_r = sc["payload"]["mass"], sc["robots"]["mass"]
    com = (m_p * st.payload_position + m_r * st.positions.sum(axis=0)) / (m_p + 6 * m_r)
    np.testing.assert_allclose(com, st.com, atol=1e-5)


def test_step_and_run_until_stop_where_asked():
    sim = carry.Simulation(carry.load(N6, set={"simulation.duration": 2}))
    assert sim.step(10) is True and sim.steps == 10
    assert sim.step() is True and sim.steps == 11
    sim.run(until=1.0)
    assert sim.time == pytest.approx(1.0)
    assert sim.run() is False and sim.steps == 1000
    assert sim.step(5) is False and sim.steps == 1000  # over: steps no more
    with pytest.raises(ValueError):
        sim.step(-1)


def test_observers_are_called_every_k_steps_with_the_state():
    sim = carry.Simulation(carry.load(N6, set={"simulation.duration": 1}))
    seen = []
    sim.observe(lambda st: seen.append((st.steps, st.time, st.com.copy())), every=50)
    sim.run()
    assert [s for s, _, _ in seen] == list(range(50, 501, 50))
    assert seen[-1][1] == pytest.approx(1.0)
    assert np.array_equal(seen[-1][2], sim.state.com)


def test_an_observer_that_raises_stops_the_step_and_raises():
    sim = carry.Simulation(carry.load(N6, set={"simulation.duration": 1}))

    def stop_at(st):
        if st.steps == 30:
            raise RuntimeError("seen enough")

    sim.observe(stop_at)
    with pytest.raises(RuntimeError, match="seen enough"):
        sim.run()
    assert sim.steps == 30
    assert sim.state.time == pytest.approx(0.06)  # what was stepped can still be read
    with pytest.raises(RuntimeError, match="cannot step on"):
        sim.step()


def test_nothing_returned_outlives_the_simulation():
    sim = carry.Simulation(carry.load(N6, set={"simulation.duration": 1}))
    sim.step(100)
    st, df, summary, sc = sim.state, sim.telemetry(), sim.summary(), sim.scenario
    held = []
    sim.observe(held.append, every=100)
    sim.run()
    del sim
    gc.collect()
    # Copies all: reading them after the world is gone reads what was copied.
    assert st.steps == 100 and st.positions.shape == (6, 2) and np.isfinite(st.positions).all()
    assert st.positions.flags.owndata or st.positions.base is not None
    assert len(df) == 3 and summary["steps"] == 100 and sc.robots == 6
    assert [h.steps for h in held] == [200, 300, 400, 500]  # every 100 steps from when it was added
    assert np.isfinite(held[-1].estimates).all()


def test_a_planned_scenario_is_planned_first():
    sim = carry.Simulation(carry.load("assets/courses/planned_gap.yaml", set={"simulation.duration": 5}))
    assert sim.plan is not None and len(sim.plan["polyline"]) >= 2
    sim.run()
    assert "plan" in sim.summary()
