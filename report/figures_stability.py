"""Stability on the test equation: x_n of the first method for k dt around its
threshold, and every method's per-step amplification with its threshold."""

import math
import os

import matplotlib.pyplot as plt

import curves
from figure_spec import Figure
from labels import decimal, difference, distinct_names
from style import PALETTE, looks
from tables import by_method, number, provenance, read_csv, rows_of

DAHLQUIST = "x' = -k x"  # the test equation of tables written before it was a column


def _factor(method, kdt, group):
    """What one step multiplies x by on x' = -k x: forward Euler's 1 - k dt to the
    places of k dt, else x_1/x_0 = R(-k dt) as measured."""
    if method == "euler":
        return f"1 - k dt = {difference(1.0, kdt)}"
    x = {int(number(r["n"])): number(r["x"]) for r in group}
    return f"R(-k dt) = {x[1] / x[0]:.3g}" if x.get(0) and 1 in x else ""


def _instability(folder, title):
    rows = read_csv(os.path.join(folder, "trajectories.csv"))
    method = rows[0]["method"]
    rows = [r for r in rows if r["method"] == method]
    thresholds = {r["method"]: r for r in read_csv(os.path.join(folder, "thresholds.csv"))}
    equation = thresholds.get(method, {}).get("test_equation", DAHLQUIST)
    fig, ax = plt.subplots()
    by_kdt = {}
    for r in rows:
        by_kdt.setdefault(number(r["kdt"]), []).append(r)
    for i, (kdt, group) in enumerate(sorted(by_kdt.items())):
        factor = _factor(method, kdt, group) if equation == DAHLQUIST else ""
        ax.plot([number(r["t"]) for r in group], [number(r["x"]) for r in group], marker="o",
                markersize=4, color=PALETTE[i % len(PALETTE)],
                label=f"k dt = {decimal(kdt)}" + (f":  {factor}" if factor else ""))
    k = number(rows[0]["k"])
    if equation == DAHLQUIST:
        t_end = max(number(r["t"]) for r in rows)
        ts = [t_end * i / 200 for i in range(201)]
        ax.plot(ts, [math.exp(-k * t) for t in ts], color="0.3", linestyle="--", marker=None,
                label="exact $e^{-kt}$")
    ax.set_ylim(-3.5, 3.5)
    ax.set_xlabel("time t (s)")
    ax.set_ylabel("$x_n$")
    ax.set_title(title or f"{method} on {equation}, k = {decimal(k)} 1/s")
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0, fontsize=12)
    caption = (f"{method} on {equation} at several k dt: each step multiplies x by the same "
               "factor, so x_n decays while that factor's modulus is below 1 and grows without "
               "bound beyond, although the exact solution decays. Forward Euler's factor is "
               "1 - k dt: it decays monotonically for k dt < 1, changes sign for 1 < k dt < 2, "
               "keeps its amplitude at k dt = 2 and grows for k dt > 2.")
    return (fig, title or f"Instability of {method}", caption,
            [os.path.relpath(os.path.join(folder, "trajectories.csv"))],
            provenance(folder, "stability"))


def _amplification(folders, title):
    names = distinct_names(folders) if len(folders) > 1 else [None]
    entries = []
    for folder, name in zip(folders, names):
        thresholds = {r["method"]: r for r in read_csv(os.path.join(folder, "thresholds.csv"))}
        for method, group in by_method(read_csv(os.path.join(folder, "stability.csv"))).items():
            threshold = number(thresholds.get(method, {}).get("measured_kdt"))
            entries.append((name, method, group, threshold))
    fig, ax = plt.subplots()
    drawn, equations = [], {}
    for i, ((name, method, group, threshold), look) in enumerate(
            zip(entries, looks([e[1] for e in entries]))):
        kdt = [number(r["kdt"]) for r in group]
        equations[group[0].get("test_equation", DAHLQUIST)] = True
        label = f"{method}: stable up to k dt = {threshold:.4g}"
        drawn.append({"name": method if name is None else f"{name}: {method}",
                      "x": kdt, "y": [number(r["amplification"]) for r in group],
                      "label": label if name is None else f"{name}: {label}",
                      "look": dict(look, marker=None)})
        theory = [number(r["theory"]) for r in group]
        if any(math.isfinite(v) for v in theory):
            # Every 4th point, each method from its own start, so equal ones both show
            ax.plot(kdt[i % 4::4], theory[i % 4::4], color=look["color"], marker=look["marker"],
                    linestyle="none", markerfacecolor="none")
        if math.isfinite(threshold):
            ax.axvline(threshold, color=look["color"], linestyle=":", linewidth=1.3)
    curves.draw(ax, drawn)
    ax.axhline(1.0, color="0.2", linewidth=1.2)
    ax.set_ylim(0, 2.5)
    ax.set_xlabel("k dt")
    ax.set_ylabel("per-step amplification $|x_{n+1}/x_n|$")
    ax.set_title(title or f"Amplification per step on {' and '.join(equations)}")
    ax.plot([], [], color="0.3", marker="o", linestyle="none", markerfacecolor="none",
            label="|R(-k dt)| (theory)")
    ax.legend(loc="upper left", fontsize=11)
    caption = ("Per-step amplification measured over 16 steps (lines) and the stability "
               "function |R(-k dt)| (open markers). A method is stable where the curve stays "
               "below |R| = 1; the dotted verticals mark each method's measured threshold.")
    return (fig, title or "Amplification and stability thresholds", caption,
            [os.path.relpath(os.path.join(f, "stability.csv")) for f in folders],
            provenance(folders[0], "stability"))


def figures(folders):
    found = [Figure("amplification", "amplification", lambda title: _amplification(folders, title))]
    with_paths = [f for f in folders if rows_of(os.path.join(f, "trajectories.csv"))]
    names = distinct_names(with_paths)
    for folder, name in zip(with_paths, names):
        method = read_csv(os.path.join(folder, "trajectories.csv"))[0]["method"]
        kind = "instability" if len(with_paths) == 1 else f"instability-{name}"
        found.append(Figure(kind, f"{method}-instability",
                            lambda title, folder=folder: _instability(folder, title)))
    return found
