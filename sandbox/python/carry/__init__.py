"""carry: decentralized collective transport (Farivarnejad & Berman) in a Box2D sandbox.

The C++ core of the `carry` program, from Python (docs/python.md):

    import carry
    sc = carry.load("assets/scenarios/paper_n6.yaml", set={"simulation.duration": 60})
    sim = carry.Simulation(sc)
    sim.run()
    sim.state.com_velocity, sim.telemetry(), sim.summary()

    carry.run(sc, out="out/n6", video="out/n6/run.mp4")      # what `carry run` does
    carry.sweep("assets/sweeps/drift_vs_team_size.yaml", jobs=2).results

Laws in Python: subclass carry.ControlLaw or carry.AvoidanceLaw, declare `params` with
carry.Param, and register the class by name (carry.register_control_law); a scenario
selects it by that name as it does a C++ law.
"""

import os as _os

from . import _carry
from ._carry import (AvoidanceCommand, AvoidanceInput, Grasp, InputError, Measurement, OutputError, ParamKind,
                     ParamSpec, PlanningError, Scenario, Simulation, State, avoidance_law_params, avoidance_laws,
                     check_law, control_law_params, control_laws, load)
from ._paths import DRAWING_MODULE as _DRAWING_MODULE

__version__ = _carry.__version__
__all__ = ["AvoidanceCommand", "AvoidanceInput", "AvoidanceLaw", "ControlLaw", "Grasp", "InputError", "Measurement",
           "OutputError", "Param", "PlanningError", "RunResult", "Scenario", "Simulation", "State", "SweepResult",
           "avoidance_law_params", "avoidance_laws", "check_law", "control_law_params", "control_laws", "load",
           "register_avoidance_law", "register_control_law", "run", "sweep"]

_carry._set_drawing_module(_DRAWING_MODULE)
for _c in (AvoidanceCommand, AvoidanceInput, Grasp, InputError, Measurement, OutputError, ParamKind, ParamSpec,
           PlanningError, Scenario, Simulation, State):
    _c.__module__ = "carry"  # carry.InputError, as users write it, in reprs and tracebacks


def _scenario(scenario):
    return scenario if isinstance(scenario, Scenario) else load(scenario)


class RunResult:
    """What carry.run wrote: summary (dict, summary.json), telemetry_path, summary_path,
    video_path (None where not written), video_frames, figure_paths, out (the folder)."""

    def __init__(self, d):
        self.__dict__.update(d)

    def telemetry(self):
        """telemetry.csv as a pandas DataFrame."""
        import pandas
        return pandas.read_csv(self.telemetry_path)

    def __repr__(self):
        return f"<carry.RunResult {self.out}: completed {self.summary.get('completed')}>"


def run(scenario, out=None, video=None, figures=False, size="1280x720", fps=30.0, speed=10.0, follow=False,
        charts=True, full_rays=False, force=False):
    """Runs a scenario (a carry.Scenario or a file's path) as `carry run` does.

    Writes telemetry.csv and summary.json into `out` (default out/<scenario's name>), with
    `video` an annotated H.264 MP4 at that path (size "WIDTHxHEIGHT", fps, speed in simulated
    seconds per video second, follow the payload, charts, full_rays), with figures=True the
    paper-style figures. Refuses a folder holding another run's summary unless force=True.
    Returns a carry.RunResult. Ctrl-C stops the run, keeps every output valid and raises
    KeyboardInterrupt.
    """
    sc = _scenario(scenario)
    if out is None:
        out = _os.path.join("out", sc.name or "run")
    return RunResult(_carry._run(sc, out, video, bool(figures), size, float(fps), float(speed), bool(follow),
                                 bool(charts), bool(full_rays), bool(force)))


class SweepResult:
    """What carry.sweep made: results (results.csv, one row per run) and aggregate
    (aggregate.csv, per cell and metric) as pandas DataFrames, table (table.csv) or None,
    out (the folder), and the counts selected, ran, skipped, failed, complete, points."""

    def __init__(self, d):
        import pandas
        self.__dict__.update(d)
        self.results = pandas.read_csv(d["results_path"])
        self.aggregate = pandas.read_csv(d["aggregate_path"])
        tables = [p for p in d["table_paths"] if p.endswith(".csv")]
        self.table = pandas.read_csv(tables[0]) if tables else None

    def __repr__(self):
        return f"<carry.SweepResult {self.out}: {self.complete} of {self.points} runs complete>"


def sweep(path, jobs=0, out=None, shard=None, force=False):
    """Runs a sweep file as `carry sweep` does, on `jobs` worker processes (0: every core),
    into `out` (default out/<sweep file's stem>), resuming the runs already complete; `shard`
    "I/N" runs one shard. Returns a carry.SweepResult with results and aggregate as
    DataFrames. Ctrl-C stops the workers (their runs are kept as interrupted) and raises
    KeyboardInterrupt; the same call resumes.
    """
    return SweepResult(_carry._sweep(path, out, int(jobs), shard or "", bool(force)))


_KINDS = {"number": ParamKind.number, "integer": ParamKind.integer, "boolean": ParamKind.boolean}


def _range(text):
    """"> 0", ">= 0", "< 1", "<= 1", "[0, 1]", "(0, 90)", "[0, 1)", None (any finite) or a
    tuple (lo, hi), closed."""
    inf = float("inf")
    if text is None:
        return -inf, inf, False, False
    if isinstance(text, tuple):
        return float(text[0]), float(text[1]), False, False
    t = text.replace(" ", "")
    for op, lo_open in ((">=", False), (">", True)):
        if t.startswith(op):
            return float(t[len(op):]), inf, lo_open, False
    for op, hi_open in (("<=", False), ("<", True)):
        if t.startswith(op):
            return -inf, float(t[len(op):]), False, hi_open
    if len(t) > 2 and t[0] in "[(" and t[-1] in "])" and "," in t:
        lo, hi = t[1:-1].split(",")
        return float(lo), float(hi), t[0] == "(", t[-1] == ")"
    raise ValueError(f"range {text!r}: expected '> 0', '>= 0', '[0, 1]', '(0, 90)' or a tuple (lo, hi)")


def Param(key, default, unit="", range=None, doc="", kind="number", within_sensing=False, live=True):
    """One parameter a law declares, as C++ laws declare theirs (agents/parameters.h):
    its key in the law's block of a scenario file, its default (a number, or a list for a
    parameter of several entries), unit, allowed range ("> 0", ">= 0", "[0, 1]", "(0, 90)",
    or a tuple (lo, hi)), a one-line doc, kind "number", "integer" or "boolean",
    within_sensing (a distance sensing.range must reach) and live (the window may change it)."""
    value = [float(v) for v in default] if isinstance(default, (list, tuple)) else [float(default)]
    if kind not in _KINDS:
        raise ValueError(f"kind {kind!r}: expected one of {sorted(_KINDS)}")
    lo, hi, lo_open, hi_open = (0.0, 1.0, False, False) if kind == "boolean" else _range(range)
    return ParamSpec(key, value, unit, lo, hi, lo_open, hi_open, doc, _KINDS[kind], bool(within_sensing), bool(live))


class ControlLaw:
    """Base of a control law written in Python; one object per robot.

    Declare `params = [carry.Param(...), ...]`; __init__(params) receives a dict of every
    declared key (defaults filled in, values checked against the table); act(m, target,
    hold) gets the robot's own carry.Measurement, the velocity its task asks for now
    (target, NumPy [vx, vy]) and whether to hold its integrators, and returns its force
    (fx, fy) [N]. Override set_params(params) for live edits and estimates() to report
    Theta_i^ = [m, a_fx, a_fy, a_v]. A robot's copy is copy.deepcopy of its object: keep the
    state in the object, never in the class or the module.
    """

    params = []

    def __init__(self, params):
        self.p = dict(params)

    def act(self, m, target, hold):
        raise NotImplementedError("a carry.ControlLaw needs act(m, target, hold) -> (fx, fy)")

    def set_params(self, params):
        self.p = dict(params)

    def estimates(self):
        return (0.0, 0.0, 0.0, 0.0)


class AvoidanceLaw:
    """Base of a local avoidance law written in Python; one object per robot.

    Declare `params`; act(inp) gets the robot's own carry.AvoidanceInput and returns a
    carry.AvoidanceCommand (the velocity its control law tracks, a force added, near, mode).
    mode_name(mode) names a mode for the videos; set uses_compass = True if it reads
    inp.rotation.
    """

    params = []
    uses_compass = False

    def __init__(self, params):
        self.p = dict(params)

    def act(self, inp):
        raise NotImplementedError("a carry.AvoidanceLaw needs act(inp) -> carry.AvoidanceCommand")

    def set_params(self, params):
        self.p = dict(params)

    def mode_name(self, mode):
        return "free" if mode == 0 else "avoid"


def register_control_law(name, cls):
    """Registers a carry.ControlLaw subclass under `name`, with its `params` table:
    `controller.kind: NAME` in a scenario selects it, its keys go in the controller block."""
    if not (isinstance(cls, type) and issubclass(cls, ControlLaw)):
        raise TypeError("register_control_law: give a subclass of carry.ControlLaw")
    _carry._register_control_law(name, list(cls.params), cls)
    return cls


def register_avoidance_law(name, cls):
    """Registers a carry.AvoidanceLaw subclass under `name`: `avoidance.law: NAME` selects
    it and the block `avoidance.NAME` gives its parameters."""
    if not (isinstance(cls, type) and issubclass(cls, AvoidanceLaw)):
        raise TypeError("register_avoidance_law: give a subclass of carry.AvoidanceLaw")
    _carry._register_avoidance_law(name, list(cls.params), cls)
    return cls
