"""Convergence: log-log error against dt with reference slopes, the fitted
order in the legend; global error (at T) and local error (one step).
Methods with step-size control add their tolerance sweeps against the mean
step T/N to the global figure."""

import math
import os

import matplotlib.pyplot as plt

import curves
from figure_spec import Figure
from labels import distinct_names
from style import looks
from tables import by_method, number, provenance, read_csv, rows_of


def _reference_slope(ax, points, p):
    """A dotted dt^p line a little below a method's points, labelled dt^p."""
    d_lo, d_hi = min(d for d, _ in points), max(d for d, _ in points)
    d_mid = math.sqrt(d_lo * d_hi)
    e_mid = math.exp(sum(math.log(e) for _, e in points) / len(points))
    xs = [d_lo, d_hi]
    ys = [0.2 * e_mid * (x / d_mid) ** p for x in xs]
    ax.plot(xs, ys, color="0.45", linestyle=":", linewidth=1.5, marker=None)
    ax.annotate(f"dt$^{{{p}}}$", (xs[-1], ys[-1]), color="0.35", fontsize=12,
                xytext=(4, -4), textcoords="offset points")


def _order_label(method, order, column):
    fitted = number(order.get(column))
    if math.isfinite(fitted):
        return f"{method}: order {fitted:.2f}"
    if order.get("note", "").startswith("every error is at round-off"):
        return f"{method}: exact here"
    return f"{method}: no order fitted"


def _series(folder, kind):
    """(method, dt or mean step, error, label, expected order) of one folder's runs."""
    orders = {r["method"]: r for r in read_csv(os.path.join(folder, "orders.csv"))}
    rows = rows_of(os.path.join(folder, "convergence.csv"))
    column = "global_error" if kind == "global" else "local_error"
    series = []
    for method, group in by_method(rows).items():
        order = orders.get(method, {})
        series.append((method, [number(r["dt"]) for r in group], [number(r[column]) for r in group],
                       _order_label(method, order, f"{kind}_order"),
                       int(number(order.get("expected_order")) or 0)))
    if kind == "global":
        for method, group in by_method(rows_of(os.path.join(folder, "adaptive.csv"))).items():
            label = _order_label(method, orders.get(method, {}), "adaptive_order")
            series.append((method, [number(r["mean_step"]) for r in group],
                           [number(r["global_error"]) for r in group],
                           label.replace(": ", " (tolerances, mean step): ", 1), 0))
    return series


def _draw(folders, kind, title):
    names = distinct_names(folders) if len(folders) > 1 else [None]
    series = [(name, s) for folder, name in zip(folders, names) for s in _series(folder, kind)]
    problem = ", ".join(dict.fromkeys(_problem(f) for f in folders))
    fig, ax = plt.subplots()
    ax.set_xscale("log")
    ax.set_yscale("log")
    drawn, slopes_drawn = [], set()
    for (name, (method, dts, errors, label, p)), look in zip(
            series, looks([s[0] for _, s in series])):
        points = [(d, e) for d, e in zip(dts, errors) if e > 0 and math.isfinite(e)]
        if not points:
            continue
        drawn.append({"name": method if name is None else f"{name}: {method}",
                      "x": [d for d, _ in points], "y": [e for _, e in points],
                      "label": label if name is None else f"{name}: {label}", "look": look})
        slope = p + (1 if kind == "local" else 0)
        above_roundoff = [(d, e) for d, e in points if e > 1e-11]
        if p and slope not in slopes_drawn and len(above_roundoff) >= 2:
            _reference_slope(ax, above_roundoff, slope)
            slopes_drawn.add(slope)
    curves.draw(ax, drawn)
    ax.set_xlabel("step size dt (s)")
    ax.set_ylabel(("global error at T" if kind == "global" else "local error of one step")
                  + "  (max-norm)")
    ax.set_title(title or f"{problem}: {kind} error against dt")
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0)
    meta = provenance(folders[0], "convergence")
    T = meta.get("parameters", {}).get("until", "T")
    if kind == "global":
        caption = (f"Global error |y_N - y(T)| after N = T/dt steps on {problem} (T = {T}) "
                   "against the step size. On log-log axes error ~ C dt^p is a line of slope "
                   "p; dotted lines show the expected slopes, the legend the fitted order. "
                   "A curve that lies on another is drawn dashed over it and says so.")
    else:
        caption = (f"Local error of one step from the exact y(t0) on {problem}: it shrinks "
                   "like dt^(p+1), one power faster than the global error, because the global "
                   "error adds up T/dt local errors.")
    sources = [os.path.relpath(os.path.join(f, "convergence.csv")) for f in folders]
    return fig, title or f"Convergence ({kind}) on {problem}", caption, sources, meta


def _problem(folder):
    rows = read_csv(os.path.join(folder, "orders.csv"))
    return rows[0]["problem"] if rows else "?"


def figures(folders):
    return [Figure(f"convergence-{kind}", f"convergence-{kind}-{_problem(folders[0])}",
                   lambda title, kind=kind: _draw(folders, kind, title))
            for kind in ("global", "local")]
