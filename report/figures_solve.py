"""Figures of solve runs, from their trajectory.csv (t and one column per
component, named as the problem or ODE file names them): every component
against t, and for a system of exactly two components its phase portrait.
Runs whose components have the same names share a figure."""

import os

import matplotlib.pyplot as plt

import curves
from figure_spec import Figure
from labels import decimal, distinct_names, seconds
from style import looks
from tables import number, read_csv, read_json


def _summary(folder):
    """problem, its description, method, step and status of a solve, from
    summary.json (the request under "parameters", the outcome under "results")."""
    summary = read_json(os.path.join(folder, "summary.json"))
    flat = {**summary.get("parameters", {}), **summary.get("results", {}), **summary}
    step = (f"dt = {decimal(number(flat['dt']))} s" if "dt" in flat else
            f"rtol = {decimal(number(flat['rtol']))}" if "rtol" in flat else "")
    return {"problem": flat.get("problem", "?"), "description": flat.get("description", ""),
            "method": flat.get("method", "?"), "step": step,
            "status": flat.get("status", "ok"), "t": number(flat.get("t_reached")),
            "provenance": summary}


class Solve:
    def __init__(self, folder, label):
        self.folder = folder
        self.info = _summary(folder)
        rows = read_csv(os.path.join(folder, "trajectory.csv"))
        self.names = [c for c in rows[0] if c != "t"] if rows else []
        self.t = [number(r["t"]) for r in rows]
        self.y = {c: [number(r[c]) for r in rows] for c in self.names}
        method = self.info["method"]
        self.label = label if method in label else f"{label} ({method})"
        if self.info["status"] != "ok":
            self.label += f" ({self.info['status']} at t = {seconds(self.info['t'])})"


def _title(solves):
    """"oscillator, m x'' = -k x (undamped spring): rk4 at dt = 0.01 s" for one run; runs of
    one problem name it once, with their methods (and their common step), as the legend does."""
    def problem(info):
        return ", ".join(p for p in (info["problem"], info["description"]) if p)

    def run(info):
        return info["method"] + (f" at {info['step']}" if info["step"] else "")

    problems = list(dict.fromkeys(problem(s.info) for s in solves))
    if len(problems) > 1:
        return "; ".join(dict.fromkeys(f"{problem(s.info)}: {run(s.info)}" for s in solves))
    steps = set(s.info["step"] for s in solves)
    if len(solves) > 1 and len(steps) == 1 and solves[0].info["step"]:
        methods = ", ".join(dict.fromkeys(s.info["method"] for s in solves))
        return f"{problems[0]}: {methods} at {solves[0].info['step']}"
    return f"{problems[0]}: " + ", ".join(dict.fromkeys(run(s.info) for s in solves))


def _solution(solves, title):
    fig, ax = plt.subplots(figsize=(9.0, 5.6))
    several = len(solves) > 1
    entries = [(s, c) for s in solves for c in s.names]
    curves.draw(ax, [{"name": f"{s.label}: {c}" if several else c, "x": s.t, "y": s.y[c],
                      "label": f"{s.label}: {c}" if several else c, "look": look}
                     for (s, c), look in zip(entries, looks([c for _, c in entries]))])
    ax.set_xlabel("time t")
    ax.set_ylabel("component value")
    ax.set_title(title or _title(solves))
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0,
              ncol=1 + len(entries) // 16)
    caption = (f"Each component of {_title(solves)} against t, one point per output time "
               "of trajectory.csv.")
    return (fig, title or _title(solves), caption,
            [os.path.relpath(os.path.join(s.folder, "trajectory.csv")) for s in solves],
            solves[0].info["provenance"])


def _phase(solves, title):
    a, b = solves[0].names
    fig, ax = plt.subplots(figsize=(7.4, 6.4))
    drawn = []
    for s, look in zip(solves, looks([s.info["method"] for s in solves])):
        drawn.append({"name": s.label, "x": s.y[a], "y": s.y[b], "label": s.label, "look": look})
        ax.plot(s.y[a][0], s.y[b][0], marker="o", markersize=10, color="0.2",
                markerfacecolor="none", linestyle="none")
    curves.draw(ax, drawn)
    ax.plot([], [], marker="o", markersize=10, color="0.2", markerfacecolor="none",
            linestyle="none", label="start")
    ax.set_xlabel(a)
    ax.set_ylabel(b)
    ax.set_title(title or f"Phase portrait: {_title(solves)}")
    ax.legend(loc="best")
    caption = (f"The solution of {_title(solves)} in its phase plane, {b} against {a}, from "
               "the start (open circle) on: a closed curve is a periodic orbit, a spiral a "
               "damped or growing one.")
    return (fig, title or f"Phase portrait: {_title(solves)}", caption,
            [os.path.relpath(os.path.join(s.folder, "trajectory.csv")) for s in solves],
            solves[0].info["provenance"])


def figures(folders):
    with_paths = [f for f in folders if os.path.isfile(os.path.join(f, "trajectory.csv"))]
    solves = [Solve(f, label) for f, label in zip(with_paths, distinct_names(with_paths))]
    groups = {}
    for s in solves:
        groups.setdefault(tuple(s.names), []).append(s)
    found = []
    F = os.path.basename(os.path.normpath(folders[0]))
    for names, group in groups.items():
        suffix = "" if len(groups) == 1 else "-" + "-".join(names[:3])
        found.append(Figure(f"solution{suffix}", f"solution-{F}{suffix}",
                            lambda title, group=group: _solution(group, title)))
        if len(names) == 2:
            found.append(Figure(f"phase{suffix}", f"phase-{F}{suffix}",
                                lambda title, group=group: _phase(group, title)))
    return found
