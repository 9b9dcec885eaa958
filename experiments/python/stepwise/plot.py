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


def _by_method(table):
    groups = {}
    for row in table.rows:
        groups.setdefault(row["method"], []).append(row)
    return groups


def _finite(x):
    return isinstance(x, float) and x == x and abs(x) != float("inf")


def _error_lines(ax, style, table, x, error):
    """One log-log line of error against x per method, finite positive errors only."""
    groups = _by_method(table)
    for (method, rows), look in zip(groups.items(), style.looks(list(groups))):
        points = [(r[x], r[error]) for r in rows if _finite(r[error]) and r[error] > 0]
        if points:
            ax.loglog(*zip(*points), label=method, **look)


def _tables_onto(result, ax):
    """The main panel of a table's figure onto ax: what the experiment is about."""
    _, _, style = _report_modules()
    tables = result.tables
    if "convergence" in tables:
        _error_lines(ax, style, tables["convergence"], "dt", "global_error")
        ax.set_xlabel("dt")
        ax.set_ylabel("global error at T (max-norm)")
    elif "work_precision" in tables:
        _error_lines(ax, style, tables["work_precision"], "rhs_evals", "error")
        ax.set_xlabel("derivative evaluations")
        ax.set_ylabel("global error at T (max-norm)")
    elif "stability" in tables:
        groups = _by_method(tables["stability"])
        for (method, rows), look in zip(groups.items(), style.looks(list(groups))):
            ax.semilogy([r["kdt"] for r in rows], [r["amplification"] for r in rows],
                        label=method, **look)
        ax.axhline(1.0, color="0.4", linewidth=1)
        ax.set_xlabel("k dt")
        ax.set_ylabel("growth per step")
    elif "problem_thresholds" in tables or "step_limit" in tables:
        rows = (tables.get("problem_thresholds") or tables["step_limit"]).rows
        names = [r["method"] for r in rows]
        theory = "theory_dt" if "problem_thresholds" in tables else "predicted_dt"
        for offset, column, label in ((-0.2, theory, "theory" if theory == "theory_dt"
                                       else "predicted"), (0.2, "measured_dt", "measured")):
            values = [r[column] if _finite(r[column]) else 0.0 for r in rows]
            ax.bar([i + offset for i in range(len(rows))], values, width=0.4, label=label)
        ax.set_xticks(range(len(names)), names)
        ax.set_yscale("log")
        ax.set_ylabel("largest stable dt (0 or none not drawn)")
    else:
        raise TypeError(f"plot(..., ax=) does not know the tables {sorted(tables)}")


def plot(result, ax=None, title=None):
    """Draw a result.  Without ax: the figures of `stepwise plot`, returned as a
    list of matplotlib Figures to restyle.  With ax: its main panel onto that
    Axes (each component against t for a solve; the total energy's drift for a
    simulation; error against dt, error against derivative evaluations, growth
    per step or the stable steps for the experiments), in the report's
    colours and markers for each method, and the Axes returned."""
    if ax is None:
        if isinstance(result, Simulation):
            import matplotlib.pyplot as plt
            _, ax = plt.subplots()
        else:
            return figures(result, title)
    _, _, style = _report_modules()
    if isinstance(result, Run):
        names = getattr(result, "components", [f"y{i}" for i in range(result.y.shape[1])])
        for i, name in enumerate(names):
            ax.plot(result.t, result.y[:, i], label=f"{result.method}: {name}")
        ax.set_xlabel("t")
        ax.set_ylabel("component value")
    elif isinstance(result, Simulation):
        look = style.looks([result.method])[0]
        ax.plot(result.t, result.energy["total"] - result.energy["total"][0], label=result.method,
                color=look["color"], linestyle=look["linestyle"])
        ax.set_xlabel("time t (s)")
        ax.set_ylabel("E(t) - E(0)  (J)")
    elif isinstance(result, Tables):
        _tables_onto(result, ax)
    else:
        raise TypeError("stepwise.plot draws a result of stepwise.solve, simulate, convergence, "
                        "work_precision, stability or step_limit")
    if title:
        ax.set_title(title)
    ax.legend()
    return ax
