"""The method lab: methods given by their coefficients (method files), their
theory beside their measurement.  Left, each method's stability region:
measured (filled) and the theoretical boundary |R(z)| = 1 (line); right,
the order its coefficients give against the order fitted from runs."""

import os

import matplotlib.pyplot as plt
import numpy as np

from figure_spec import Figure
from figures_regions import _grid
from style import looks
from tables import by_method, number, provenance, read_csv, read_json


def _draw(folder, title):
    methods = read_json(os.path.join(folder, "method_lab.json"))["methods"]
    colours = [look["color"] for look in looks(methods)]
    regions = by_method(read_csv(os.path.join(folder, "region", "region.csv")))
    orders = {r["method"]: r for r in read_csv(os.path.join(folder, "orders", "orders.csv"))}
    problem = orders[methods[0]]["problem"]
    fig, (left, right) = plt.subplots(1, 2, figsize=(14.0, 6.6), layout="constrained",
                                      gridspec_kw={"width_ratios": [1.25, 1.0]})
    handles = []
    for method, colour in zip(methods, colours):
        re, im, growth = _grid(regions[method], "growth")
        left.contourf(re, im, np.where(growth <= 1.0, 1.0, 0.0), levels=[0.5, 1.5],
                      colors=[colour], alpha=0.12)
        _, _, theory = _grid(regions[method], "theory")
        left.contour(re, im, theory, levels=[1.0], colors=[colour], linewidths=2.0)
        handles.append(plt.Line2D([], [], color=colour, linewidth=2.0, label=method))
    left.axhline(0, color="0.5", linewidth=0.8)
    left.axvline(0, color="0.5", linewidth=0.8)
    left.set_aspect("equal")
    left.set_xlabel("Re(z),  z = λ dt")
    left.set_ylabel("Im(z)")
    left.set_title("regions: |R(z)| = 1 (line), measured (fill)")
    left.legend(handles=handles, loc="lower left", fontsize=10)

    x = np.arange(len(methods))
    theory_orders = [number(orders[m].get("theory_order", "nan")) for m in methods]
    fitted = [number(orders[m]["global_order"]) for m in methods]
    right.bar(x - 0.18, theory_orders, width=0.36, color="0.75", label="from the coefficients")
    right.bar(x + 0.18, fitted, width=0.36, color=colours, label=f"fitted on {problem}")
    right.set_xticks(x)
    right.set_xticklabels(methods, rotation=30, ha="right")
    right.set_ylabel("global order")
    right.set_xlabel("method")
    right.set_title("order: theory and measurement")
    right.legend(loc="upper left", fontsize=10)
    caption = ("Methods read from method files (integrators/methods/): on the left each "
               "one's stability region, the line computed from its coefficients (R(z) of "
               "the Butcher table; for a multistep method the largest root of "
               "rho - z sigma) over the region measured by stepping y' = λy; on the "
               "right the order its order conditions or error constants give (grey) "
               f"beside the global order fitted from runs on {problem}.")
    fig.suptitle(title or "Method files: their theory beside their measurement")
    return (fig, title or "The method lab: theory beside measurement", caption,
            [os.path.relpath(os.path.join(folder, "region", "region.csv")),
             os.path.relpath(os.path.join(folder, "orders", "orders.csv"))],
            provenance(os.path.join(folder, "orders"), "convergence"))


def figures(folders):
    return [Figure("method-lab" if len(folders) == 1 else f"method-lab-{os.path.basename(f)}",
                   "method-lab", lambda title, f=f: _draw(f, title)) for f in folders]
