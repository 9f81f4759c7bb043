# Laws written in Python: registered by name with their parameters, selected from a
# scenario file, run by the decentralization check, and computing exactly what the same
# law in C++ computes.
import textwrap

import numpy as np
import pytest

import carry
import laws
from conftest import N6, ROOT

laws.register()
FIG9 = ROOT / "assets" / "courses" / "fig9.yaml"


def test_a_python_control_law_gives_the_cpp_laws_run_exactly():
    runs = {}
    for kind in ("pi", "python_pi"):
        sim = carry.Simulation(carry.load(N6, set={"simulation.duration": 30, "controller": {"kind": kind}}))
        sim.run()
        runs[kind] = sim.telemetry().to_numpy()
    assert np.array_equal(runs["pi"], runs["python_pi"])


def test_a_python_avoidance_law_gives_the_cpp_laws_run_exactly():
    runs = {}
    for law in ("firas", "python_firas"):
        sc = carry.load(FIG9, set={"simulation.duration": 30, "avoidance.law": law,
                                   f"avoidance.{law}": {"gain": 1.0, "influence": 1.5}})
        sim = carry.Simulation(sc)
        sim.run()
        runs[law] = (sim.telemetry().to_numpy(), sim.summary()["obstacles"]["min_clearance"], sim.state.mode_names)
    assert np.array_equal(runs["firas"][0], runs["python_firas"][0])
    assert runs["firas"][1] == runs["python_firas"][1] < 1.5  # the obstacle was within influence
    assert runs["python_firas"][2] == runs["firas"][2]


def test_a_scenario_file_selects_a_python_law_and_its_keys_are_checked(tmp_path):
    f = tmp_path / "python_pi.yaml"
    f.write_text(textwrap.dedent("""\
        robots: {count: 4, placement: even}
        controller: {kind: python_pi, k: 0.5, k_i: 0.5}
        simulation: {duration: 10}
        """))
    sc = carry.load(f)
    assert sc.controller == "python_pi" and sc.to_dict()["controller"]["k"] == 0.5
    f.with_name("bad.yaml").write_text(f.read_text().replace("k: 0.5,", "k: -1,"))
    with pytest.raises(carry.InputError, match=r"bad.yaml:2:\d+: controller.k: must be > 0"):
        carry.load(f.with_name("bad.yaml"))
    with pytest.raises(carry.InputError, match="the control law 'python_pi' takes k, k_i"):
        carry.load(f, set={"controller.gamma": 0.6})
    sim = carry.Simulation(sc)
    sim.run()
    assert sim.summary()["controller"] == "python_pi"


def test_the_decentralization_check_runs_python_laws():
    assert carry.check_law("python_pi") == ""
    assert carry.check_law("python_pi", "python_firas") == ""
    assert carry.check_law("composite", "python_firas") == ""
    why = carry.check_law("shared_pi")
    assert "change when another robot is ticked in turn" in why


def test_an_error_in_a_python_law_is_raised_from_the_step():
    class Broken(laws.PythonPI):
        def act(self, m, target, hold):
            if m.t > 0.5:
                raise ZeroDivisionError("broken law")
            return super().act(m, target, hold)

    class Wrong(laws.PythonPI):
        def act(self, m, target, hold):
            return (1.0, 2.0, 3.0)

    carry.register_control_law("broken_pi", Broken)
    carry.register_control_law("wrong_pi", Wrong)
    sim = carry.Simulation(carry.load(N6, set={"controller": {"kind": "broken_pi"}}))
    with pytest.raises(ZeroDivisionError, match="broken law"):
        sim.run()
    assert sim.time == pytest.approx(0.5, abs=0.01)
    with pytest.raises(TypeError, match=r"act: expected two numbers"):
        carry.Simulation(carry.load(N6, set={"controller": {"kind": "wrong_pi"}})).step(1)
    with pytest.raises(TypeError):
        carry.register_control_law("not_a_law", object)


def test_a_python_law_runs_in_a_sweeps_worker_processes(tmp_path):
    f = tmp_path / "sweep.yaml"
    f.write_text(textwrap.dedent(f"""\
        base: {N6}
        set: {{simulation.duration: 5, controller: {{kind: python_pi}}}}
        grid: {{controller.k: [0.2, 0.4]}}
        seeds: 2
        metrics: [final_drift, final_speed]
        """))
    res = carry.sweep(f, jobs=2, out=tmp_path / "out")
    assert (res.ran, res.failed) == (4, 0)
    # Each worker ran the Python law: the same runs as in this process.
    sim = carry.Simulation(carry.load(N6, set={"simulation.duration": 5, "controller": {"kind": "python_pi", "k": 0.4},
                                               "simulation.seed": 2}))
    sim.run()
    row = res.results[(res.results["controller.k"] == 0.4) & (res.results["simulation.seed"] == 2)]
    assert row["final_speed"].item() == pytest.approx(sim.summary()["final_speed"], rel=1e-12)
