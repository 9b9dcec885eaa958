"""stepwise.plot: a result drawn by the figure code of `stepwise plot`
(report/), so a notebook shows what the command line draws, and a lecturer
can restyle the matplotlib objects it returns."""

import json
import os
import sys
import tempfile

from . import _stepwise
from .results import Run, Simulation, Tables


def _report_modules():
    folder = str(_stepwise.report_directory())
    if folder not in sys.path:
        sys.path.insert(0, folder)
    import figures
    import run_kinds
    import style
    return figures, run_kinds, style


def _write_run(result, folder):
    """The files `stepwise solve` or `simulate` would have written for the figures."""
    if isinstance(result, Tables):
        for name, text in result.files.items():
            with open(os.path.join(folder, name), "w", encoding="utf-8") as f:
                f.write(text)
        return
    if isinstance(result, Run):
        names = getattr(result, "components", [f"y{i}" for i in range(result.y.shape[1])])
        with open(os.path.join(folder, "trajectory.csv"), "w", encoding="utf-8") as f:
            f.write(",".join(["t", *names]) + "\n")
            for t, row in zip(result.t, result.y):
                f.write(",".join(repr(float(v)) for v in (t, *row)) + "\n")
        step = {"dt": result.stats["last_step"]} if "dt" not in result.stats else {}
        summary = {"experiment": "summary", "command": "stepwise.solve",
                   "parameters": {"problem": getattr(result, "problem", "python function"),
                                  "description": getattr(result, "description", ""),
                                  "method": result.method, **step},
                   "results": {"status": result.status, "t_reached": result.stats["t_reached"]}}
        with open(os.path.join(folder, "final_state.csv"), "w", encoding="utf-8") as f:
            f.write("component,name,value,reference,abs_error\n")
        with open(os.path.join(folder, "summary.json"), "w", encoding="utf-8") as f:
            json.dump(summary, f)
        return
    raise TypeError("stepwise.plot draws a result of stepwise.solve, convergence, "
                    "work_precision, stability or step_limit; for a simulation, pass ax=")


def figures(result, title=None):
    """The matplotlib Figures `stepwise plot` would save for this result, drawn."""
    figure_code, run_kinds, style = _report_modules()
    style.apply()
    with tempfile.TemporaryDirectory(prefix="stepwise-plot-") as folder:
        _write_run(result, folder)
        kinds = run_kinds.detect(folder)
        drawn = []
        for function, folders in figure_code.grouped([(folder, kinds)]):
            for spec in function(folders):
                drawn.append(spec.draw(title)[0])
    return drawn


def plot(result, ax=None, title=None):
    """Draw a result.  Without ax: the figures of `stepwise plot`, returned as a
    list of matplotlib Figures.  With ax (a solve or a simulation): its lines
    onto that Axes (each component against t; the total energy against t), in
    the report's style for the method, and the Axes returned."""
    if ax is None:
        if isinstance(result, Simulation):
            import matplotlib.pyplot as plt
            _, ax = plt.subplots()
        else:
            return figures(result, title)
    _, _, style = _report_modules()
    look = style.looks([result.method])[0]
    if isinstance(result, Run):
        names = getattr(result, "components", [f"y{i}" for i in range(result.y.shape[1])])
        for i, name in enumerate(names):
            ax.plot(result.t, result.y[:, i], label=f"{result.method}: {name}")
        ax.set_xlabel("t")
        ax.set_ylabel("component value")
    elif isinstance(result, Simulation):
        ax.plot(result.t, result.energy["total"] - result.energy["total"][0], label=result.method,
                color=look["color"], linestyle=look["linestyle"])
        ax.set_xlabel("time t (s)")
        ax.set_ylabel("E(t) - E(0)  (J)")
    else:
        raise TypeError("plot(..., ax=) draws a solve or a simulation; tables come as figures")
    if title:
        ax.set_title(title)
    ax.legend()
    return ax
