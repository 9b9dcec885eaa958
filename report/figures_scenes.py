"""Figures of simulated scenes, from simulate runs or a folder of them (one
sub-folder per method): the total energy over time of every run; for a
scene with a shape to see (SHAPE_PARTICLES or more particles) four frames of
one run; for a smaller one the motion of its last particle under each run.
Titles, steps and stops come from each run's summary.json."""

import math
import os

import matplotlib.pyplot as plt
from matplotlib.collections import LineCollection

import curves
import run_kinds
from figure_spec import Figure
from labels import distinct_names, scene_title, seconds, steps
from style import looks, sparse_symlog_ticks
from tables import number, read_csv, read_json

SHAPE_PARTICLES = 50
# The run whose frames are shown: the first of these that ended ok, else the first ok
SNAPSHOT_PREFERENCE = ["rk4", "dopri5", "cvode:bdf", "verlet"]


class Run:
    def __init__(self, path, label):
        self.path = os.path.normpath(path)
        self.summary = read_json(os.path.join(path, "summary.json"))
        self.method = self.summary.get("method", os.path.basename(path))
        self.label = label if self.method in label else f"{label} ({self.method})"
        self.ok = self.summary.get("status", "ok") == "ok"

    def table(self, name):
        return read_csv(os.path.join(self.path, name))

    def stop_note(self, rows):
        """'' for a run that ended ok, else where it stopped, from summary.json."""
        if self.ok:
            return ""
        t = self.summary.get("t_end_reached", number(rows[-1]["t"]) if rows else math.nan)
        return f"{self.summary.get('status', '?')} at t = {seconds(t)}"

    def particles(self):
        if "particles" in self.summary:
            return int(self.summary["particles"])
        rows = self.table("trajectory.csv")
        return sum(1 for r in rows if r["t"] == rows[0]["t"])


def _runs(folder):
    return [folder] if "simulate" in run_kinds.detect(folder) else run_kinds.scene_runs(folder)


def _scenes(runs):
    return ", ".join(dict.fromkeys(scene_title(r.summary) for r in runs))


def _label(run, *notes):
    notes = "; ".join(n for n in notes if n)
    return f"{run.label} ({notes})" if notes else run.label


def _energy(runs, title):
    series = []
    for run in runs:
        rows = run.table("energy.csv")
        if rows:
            E0 = number(rows[0]["total"])
            series.append((run, [number(r["t"]) for r in rows],
                           [number(r["total"]) - E0 for r in rows], run.stop_note(rows)))
    largest = max((abs(e) for _, _, E, _ in series for e in E), default=0.0)
    # Linear within a thousandth of the largest change, at most 1e-4 J
    linthresh = min(1e-4, 10.0 ** math.floor(math.log10(1e-3 * largest))) if largest > 0 else 1e-4
    step, own_steps = steps([s[0].summary for s in series])
    fig, ax = plt.subplots()
    ax.set_yscale("symlog", linthresh=linthresh)
    drawn = []
    for (run, t, E, note), look, own in zip(series, looks([s[0].method for s in series]),
                                            own_steps):
        drawn.append({"name": run.label, "x": t, "y": E, "label": _label(run, own, note),
                      "look": look})
        if note:
            ax.plot(t[-1], E[-1], marker="X", markersize=12, color=look["color"], linestyle="none")
    curves.draw(ax, drawn)
    sparse_symlog_ticks(ax, linthresh)
    ax.set_xlabel("time t (s)")
    ax.set_ylabel("E(t) - E(0)  (J)")
    ax.set_title(title or f"Energy drift: {_scenes(runs)}" + (f" ({step})" if step else ""))
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0)
    caption = (f"Total energy change over time on {_scenes(runs)}, one curve per run"
               + (f" ({step})" if step else "") + ". On an undamped oscillator forward Euler "
               "pumps energy in (a factor 1 + (w dt)^2 per step), backward Euler drains it, the "
               "symplectic methods (symplectic Euler, Verlet) keep it bounded about its start "
               "and RK4 drifts slowly. X marks where a run stopped. The axis is linear within "
               f"{linthresh:g} J of zero and logarithmic beyond.")
    return (fig, title or f"Energy drift: {_scenes(runs)}", caption,
            [os.path.relpath(os.path.join(r.path, "energy.csv")) for r in runs], runs[0].summary)


def _motion(runs, title):
    paths = []
    for run in runs:
        rows = run.table("trajectory.csv")
        last = max(int(r["particle"]) for r in rows)
        paths.append((run, [r for r in rows if int(r["particle"]) == last], last))
    # The coordinate the last particle moves most along, and its range, over the
    # runs that ended ok (a blow-up would set both)
    steady = [p for p in paths if p[0].ok] or paths

    def values(a):
        return [number(r[a]) for _, tip, _ in steady for r in tip]
    axis = max((a for a in ("x", "y", "z") if a in paths[0][1][0]),
               key=lambda a: max(values(a)) - min(values(a)))
    lo, hi = min(values(axis)), max(values(axis))
    pad = 0.15 * ((hi - lo) or max(abs(hi), 1.0))
    step, own_steps = steps([p[0].summary for p in paths])
    fig, ax = plt.subplots()
    ax.set_ylim(lo - pad, hi + pad)
    drawn = []
    for (run, tip, _), look, own in zip(paths, looks([p[0].method for p in paths]), own_steps):
        t, q = [number(r["t"]) for r in tip], [number(r[axis]) for r in tip]
        note = run.stop_note(tip)
        drawn.append({"name": run.label, "x": t, "y": q, "label": _label(run, own, note),
                      "look": look})
        if note:  # at the edge when the run left the axes
            ax.plot(t[-1], min(max(q[-1], lo - pad), hi + pad), marker="X", markersize=12,
                    color=look["color"], linestyle="none", clip_on=False)
    curves.draw(ax, drawn)
    ax.set_ylim(lo - pad, hi + pad)
    ax.set_xlabel("time t (s)")
    ax.set_ylabel(f"{axis} of particle {paths[0][2]}, the last (m)")
    ax.set_title(title or f"{_scenes(runs)}: the last particle" + (f" ({step})" if step else ""))
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0)
    caption = (f"The last particle of {_scenes(runs)} along {axis}, under each run"
               + (f" ({step})" if step else "") + ", from trajectory.csv. X marks where a run "
               "stopped: a method whose step is beyond its stability limit for the scene's "
               "fastest mode blows up, while a stable one follows the slow motion.")
    return (fig, title or f"The last particle of {_scenes(runs)}", caption,
            [os.path.relpath(os.path.join(r.path, "trajectory.csv")) for r in runs],
            runs[0].summary)


def _snapshot_run(runs):
    ok = [r for r in runs if r.ok] or runs
    return next((r for m in SNAPSHOT_PREFERENCE for r in ok if r.method == m), ok[0])


def _snapshots(run, title):
    frames = {}
    for r in run.table("trajectory.csv"):
        frames.setdefault(number(r["t"]), []).append(r)
    # springs.csv beside the run, or beside the runs of a report folder
    beside = [os.path.join(f, "springs.csv") for f in (run.path, os.path.dirname(run.path))]
    springs = next(([(int(r["a"]), int(r["b"])) for r in read_csv(path)]
                    for path in beside if os.path.exists(path)), [])
    times = sorted(frames)
    chosen = [times[round(i * (len(times) - 1) / 3)] for i in range(4)]
    points = {t: sorted(frames[t], key=lambda r: int(r["particle"])) for t in chosen}
    xs = [number(r["x"]) for t in chosen for r in points[t]]
    ys = [number(r["y"]) for t in chosen for r in points[t]]
    # Equal scales on both axes, padded; a flat shape still gets some height
    width = (max(xs) - min(xs)) or 1.0
    height = max(max(ys) - min(ys), 0.2 * width)
    x_mid, y_mid = (max(xs) + min(xs)) / 2, (max(ys) + min(ys)) / 2
    pad = 0.06 * max(width, height)
    panel = 3.5  # inches wide, as high as the shape needs up to 4.5
    panel_height = min(panel * (height + 2 * pad) / (width + 2 * pad), 4.5)
    fig, axes = plt.subplots(1, 4, figsize=(4 * panel + 1.2, panel_height + 1.7), sharex=True,
                             sharey=True, layout="constrained")
    colour = looks([run.method])[0]["color"]
    for ax, t in zip(axes, chosen):
        x = [number(r["x"]) for r in points[t]]
        y = [number(r["y"]) for r in points[t]]
        if springs:
            ax.add_collection(LineCollection([[(x[a], y[a]), (x[b], y[b])] for a, b in springs],
                                             colors="0.6", linewidths=0.5))
        ax.plot(x, y, "o", color=colour, markersize=3 if len(x) > 200 else 5)
        ax.set_xlim(x_mid - width / 2 - pad, x_mid + width / 2 + pad)
        ax.set_ylim(y_mid - height / 2 - pad, y_mid + height / 2 + pad)
        ax.set_aspect("equal")
        ax.set_title(f"t = {t:.3g} s")
        ax.set_xlabel("x (m)")
    axes[0].set_ylabel("y (m)")
    step = steps([run.summary])[0]
    scene = scene_title(run.summary)
    fig.suptitle(title or f"{scene} under {run.method}" + (f" ({step})" if step else ""))
    caption = (f"Four frames of {scene} simulated with {run.method}"
               + (f" ({step})" if step else "") + ", from its trajectory.csv (particles as "
               "dots" + (", springs as grey lines" if springs else "") + ", in the x-y plane).")
    return (fig, title or f"{scene} under {run.method}", caption,
            [os.path.relpath(os.path.join(run.path, "trajectory.csv"))], run.summary)


def figures(folders):
    """Energy of every run; per folder given, snapshots of one of its runs when its
    scene has a shape to see, else (per scene) the motion of the last particle."""
    groups = [(folder, _runs(folder)) for folder in folders]
    labels = iter(distinct_names([p for _, paths in groups for p in paths]))
    groups = [(folder, [Run(p, next(labels)) for p in paths]) for folder, paths in groups]
    runs = [r for _, group in groups for r in group]
    F = os.path.basename(os.path.normpath(folders[0]))
    energy_name = F if F.startswith("energy-") else f"energy-{F}"
    found = [Figure("energy", energy_name, lambda title: _energy(runs, title))]
    small = {}
    for folder, group in groups:
        if group[0].particles() >= SHAPE_PARTICLES:
            run = _snapshot_run(group)
            name = os.path.basename(os.path.normpath(folder))
            found.append(Figure("snapshots" if len(groups) == 1 else f"snapshots-{name}",
                                f"snapshots-{name}", lambda title, run=run: _snapshots(run, title)))
        else:
            for run in group:
                small.setdefault(run.summary.get("scene", ""), []).append(run)
    for scene, group in small.items():
        kind = "motion" if len(small) == 1 else f"motion-{scene_title(group[0].summary)}"
        found.append(Figure(kind, F if F != energy_name else f"motion-{F}",
                            lambda title, group=group: _motion(group, title)))
    return found
