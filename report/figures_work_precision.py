"""Work-precision: the global error of each solve against its wall time and
against its derivative evaluations, the cost every method counts alike."""

import math
import os

import matplotlib.pyplot as plt

import curves
from figure_spec import Figure
from labels import distinct_names
from style import looks
from tables import by_method, number, provenance, read_csv


def _draw(folders, title):
    names = distinct_names(folders) if len(folders) > 1 else [None]
    entries, problems = [], {}
    for folder, name in zip(folders, names):
        rows = read_csv(os.path.join(folder, "work_precision.csv"))
        problems.update(dict.fromkeys(r["problem"] for r in rows[:1]))
        for method, group in by_method(rows).items():
            good = [r for r in group if 0 < number(r["error"]) < math.inf]
            if good:
                entries.append((name, method, good))
    fig, (ax_time, ax_evals) = plt.subplots(1, 2, figsize=(13.5, 6.0), sharey=True,
                                            layout="constrained")
    styles = looks([method for _, method, _ in entries])
    for ax, column in ((ax_time, "wall_seconds"), (ax_evals, "rhs_evals")):
        ax.set_xscale("log")
        ax.set_yscale("log")
        curves.draw(ax, [{"name": method if name is None else f"{name}: {method}",
                          "label": method if name is None else f"{name}: {method}",
                          "x": [number(r[column]) for r in good],
                          "y": [number(r["error"]) for r in good], "look": look}
                         for (name, method, good), look in zip(entries, styles)])
    ax_time.set_xlabel("wall time per solve (s, median of repeats)")
    ax_evals.set_xlabel("derivative evaluations")
    ax_time.set_ylabel("global error at T (max-norm)")
    ax_evals.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0)
    problem = ", ".join(problems) or "?"
    fig.suptitle(title or f"Work-precision on {problem}: what accuracy costs")
    caption = ("Each point is one solve: a fixed dt for the fixed-step methods, a tolerance "
               "rtol = atol for the adaptive ones. Lower left is better. Derivative "
               "evaluations are the machine-independent cost; wall time adds the linear "
               "algebra and overheads. High-order methods win at tight accuracy, low-order "
               "ones only at loose accuracy.")
    return (fig, title or f"Work-precision on {problem}", caption,
            [os.path.relpath(os.path.join(f, "work_precision.csv")) for f in folders],
            provenance(folders[0], "work_precision"))


def figures(folders):
    return [Figure("work-precision", "work-precision", lambda title: _draw(folders, title))]
