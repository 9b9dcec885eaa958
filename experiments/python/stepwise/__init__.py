"""stepwise: the C++ integrators, problems, particle scenes and experiments of
the stepwise command line, for notebooks.

    import stepwise
    run = stepwise.solve("kepler", "rk4", dt=1e-3)          # run.t, run.y (NumPy)
    orders = stepwise.convergence("dahlquist", ["euler", "rk4"]).orders
    sim = stepwise.simulate("cloth.toml", method="rk4", dt=1e-3, until=1.0)
    stepwise.solve(lambda t, y: -y, y0=[1.0], t_span=(0, 1), method="heun", dt=0.01)

Bad input raises ValueError with the command line's message (a file's
mistakes at FILE:LINE:COLUMN); a solver failure RuntimeError (a diverged run
is a result, with status "diverged"); Ctrl-C stops a run with
KeyboardInterrupt.  C++ runs without the GIL."""

import os

from . import _stepwise
from .plot import figures, plot
from .progress import callback as _progress
from .results import Run, Simulation, Table, Tables

__version__ = _stepwise.__version__
__all__ = ["methods", "problems", "solve", "simulate", "convergence", "work_precision",
           "stability", "step_limit", "plot", "figures", "Run", "Simulation", "Table", "Tables"]


def methods():
    """Every method by name: the fields of `stepwise methods` as a list of dicts."""
    return _stepwise.methods()


def problems():
    """The reference problems and shipped ODE files (ode:NAME), as a list of dicts."""
    return _stepwise.problems()


def _result(raw):
    """A failed run is not a result (the command line exits 1): RuntimeError."""
    if raw["status"] == "failed":
        raise RuntimeError(raw["message"])
    return raw


def _names(methods_):
    if isinstance(methods_, str):
        return [m.strip() for m in methods_.split(",") if m.strip()]
    return [os.fspath(m) for m in methods_]


def _is_scene_text(scene):
    return isinstance(scene, str) and "\n" in scene and not os.path.exists(scene)


def solve(problem, method=None, dt=None, rtol=None, atol=None, until=None, params=None,
          frame_dt=None, output_every=1, settings=None, max_steps=100_000_000, progress=False,
          *, y0=None, t_span=None, jac=None):
    """One solve.  `problem` is a problem's name, an ODE file (.toml, or
    "ode:NAME"), or a Python function f(t, y) returning y' (then give y0 and
    t_span, and optionally jac(t, y)).  Returns a Run: .t, .y, .status, .stats."""
    if method is None:
        raise ValueError("give method=, e.g. method='rk4' (see stepwise.methods())")
    every = int(output_every)
    if callable(problem):
        if y0 is None or t_span is None:
            raise ValueError("a Python right-hand side needs y0=[...] and t_span=(t0, t1)")
        t0, t1 = (float(t) for t in t_span)
        return Run(_result(_stepwise.solve_function(
            problem, jac, [float(v) for v in y0], t0, t1, os.fspath(method), dt, rtol, atol,
            settings or {}, frame_dt, every, max_steps, _progress(progress, "solve"))))
    if y0 is not None or t_span is not None or jac is not None:
        raise ValueError("y0, t_span and jac are for a Python right-hand side; a named problem "
                         "has its own (set parameters with params=)")
    return Run(_result(_stepwise.solve_problem(
        os.fspath(problem), os.fspath(method), dt, rtol, atol, until, params or {},
        settings or {}, frame_dt, every, max_steps, _progress(progress, "solve"))))


def simulate(scene, method="rk4", dt=None, until=None, frame_dt=None, settings=None, rtol=None,
             atol=None, output_every=1, progress=False):
    """One particle scene: a scene file's path, or its TOML text.  Values not
    given come from the scene's [simulation] table.  Returns a Simulation:
    .t, .x, .v, .energy, .status, .message, .effects."""
    text = _is_scene_text(scene)
    return Simulation(_result(_stepwise.simulate_scene(
        scene if text else os.fspath(scene), text, os.fspath(method), dt, rtol, atol, until,
        settings or {}, frame_dt, int(output_every), _progress(progress, "simulate"))))


def convergence(problem=None, methods=("euler", "rk4"), scene=None, until=None, dt_max=None,
                dt_min=None, points=9, tol_max=1e-3, tol_min=1e-11, per_decade=1, params=None):
    """The convergence experiment: Tables with .convergence (the errors by dt),
    .orders (the fitted orders) and, for adaptive methods, .adaptive."""
    if (problem is None) == (scene is None):
        raise ValueError("give a problem or a scene")
    return Tables("convergence", _stepwise.convergence_tables(
        os.fspath(problem) if problem is not None else "",
        os.fspath(scene) if scene is not None else "", _names(methods), until, dt_max, dt_min,
        points, tol_max, tol_min, per_decade, params or {}))


def work_precision(problem=None, methods=("rk4", "dopri5"), scene=None, until=None, tol_max=1e-2,
                   tol_min=1e-12, per_decade=1, dt_max=None, dt_min=None, points=11,
                   min_seconds=0.2, params=None, settings=None):
    """Error against cost: Tables with .work_precision (error, rhs_evals, wall_seconds, ...)."""
    if (problem is None) == (scene is None):
        raise ValueError("give a problem or a scene")
    return Tables("work-precision", _stepwise.work_precision_tables(
        os.fspath(problem) if problem is not None else "",
        os.fspath(scene) if scene is not None else "", _names(methods), until, tol_max, tol_min,
        per_decade, dt_max, dt_min, points, min_seconds, params or {}, settings or {}))


def stability(methods=("euler", "rk4"), k=10.0, kdt_min=0.1, kdt_max=3.0, points=30,
              problem=None, steps=200, params=None):
    """Growth per step on x' = -k x: Tables with .stability, .thresholds and
    .trajectories; or, with problem=, the largest stable dt on that problem's
    linear part: .problem_thresholds and .eigenvalues."""
    if problem is not None:
        return Tables("stability", _stepwise.problem_stability_tables(
            os.fspath(problem), _names(methods), steps, params or {}))
    return Tables("stability", _stepwise.stability_tables(_names(methods), k, kdt_min, kdt_max,
                                                          points))


def step_limit(scene, methods=("euler", "rk4"), until=None):
    """Each method's largest stable dt on a scene, predicted and measured: Tables
    with .step_limit."""
    return Tables("step-limit", _stepwise.step_limit_tables(os.fspath(scene), until,
                                                           _names(methods)))
