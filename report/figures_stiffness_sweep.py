"""Where implicit methods pay: on the stiff cloth over a fixed time, each
method's wall time against the springs' stiffness k, log-log, one line per
method.  Explicit methods run at the largest stable step of a ladder, the
implicit ones at one large dt; a run the stability measure did not pass (it
gained energy) is drawn hollow and named in the legend."""

import os

import matplotlib.pyplot as plt

from figure_spec import Figure
from style import looks
from tables import by_method, number, provenance, read_csv


def _draw(folders, title):
    folder = folders[0]
    rows = read_csv(os.path.join(folder, "stiffness_sweep.csv"))
    groups = by_method(rows)
    parameters = provenance(folder, "stiffness_sweep").get("parameters", {})
    fig, ax = plt.subplots(figsize=(11.0, 5.6))
    ax.set_xscale("log")
    ax.set_yscale("log")
    for (method, runs), look in zip(groups.items(), looks(list(groups))):
        k = [number(r["k"]) for r in runs]
        wall = [number(r["wall_seconds"]) for r in runs]
        stable = [r.get("stable", "true") == "true" for r in runs]
        dts = sorted({number(r["dt"]) for r in runs})
        explicit = len(runs) > 1 and len(dts) > 1
        step = "largest stable dt" if explicit else f"dt {dts[0]:g}"
        reasons = sorted({r.get("instability", "") or "unstable" for r, ok in zip(runs, stable)
                          if not ok})
        unstable = f", hollow: {', '.join(reasons)}" if reasons else ""
        ax.plot(k, wall, color=look["color"], linestyle=look["linestyle"],
                label=f"{method} ({step}{unstable})")
        for x, y, ok in zip(k, wall, stable):
            ax.plot([x], [y], linestyle="none", marker=look["marker"], color=look["color"],
                    markerfacecolor=look["color"] if ok else "white", markersize=9)
    ax.set_xlabel("spring stiffness k (N/m)")
    ax.set_ylabel("wall time (s)")
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0, fontsize=11)
    until = f"{number(parameters['until']):g}" if "until" in parameters else "?"
    scene = parameters.get("scene", "the stiff cloth")
    ax.set_title(title or f"Wall time against stiffness, {until} s of motion")
    caption = (f"Wall time of {until} s of motion on {scene}, against the spring stiffness: "
               "explicit methods at the largest stable step of dt = 1e-2 / 2^j, implicit ones "
               "at one large dt; hollow markers are runs the stability measure did not pass.")
    return (fig, title or "Wall time against stiffness", caption,
            [os.path.relpath(os.path.join(folder, "stiffness_sweep.csv"))],
            provenance(folder, "stiffness_sweep"))


def figures(folders):
    return [Figure("stiffness-sweep", "stiffness-sweep", lambda title: _draw(folders[:1], title))]
