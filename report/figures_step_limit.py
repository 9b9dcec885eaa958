"""Step limits on a scene: each method's largest stable dt as predicted from
the stiffest modes at t = 0 (open) and as measured by runs (filled), on a
log scale, with the ratio measured / predicted above."""

import math
import os

import matplotlib.pyplot as plt

from figure_spec import Figure
from labels import distinct_names
from style import looks
from tables import number, provenance, read_csv


def _scene(folder):
    scene = provenance(folder, "step_limit").get("parameters", {}).get("scene", "")
    return os.path.splitext(os.path.basename(scene))[0].replace("_", " ") or "?"


def _draw(folders, title):
    names = distinct_names(folders) if len(folders) > 1 else [None]
    entries = [(name, r) for folder, name in zip(folders, names)
               for r in read_csv(os.path.join(folder, "step_limit.csv"))]
    fig, ax = plt.subplots(figsize=(max(5.0, 1.4 * len(entries) + 1.5), 5.6))
    ax.set_yscale("log")
    for x, ((name, r), look) in enumerate(zip(entries, looks([r["method"] for _, r in entries]))):
        predicted, measured = number(r["predicted_dt"]), number(r["measured_dt"])
        ax.plot([x], [measured], linestyle="none", marker=look["marker"], color=look["color"],
                markersize=10)
        # A ring around the measured marker where they agree
        ax.plot([x], [predicted], linestyle="none", marker=look["marker"], color=look["color"],
                markerfacecolor="none", markersize=17, markeredgewidth=2)
        if math.isfinite(predicted) and math.isfinite(measured) and predicted > 0:
            ax.annotate(f"{measured / predicted:.2f}x", (x, max(predicted, measured)),
                        xytext=(0, 14), textcoords="offset points", ha="center", fontsize=12)
    ax.set_xticks(range(len(entries)))
    ax.set_xticklabels([r["method"] if name is None else f"{r['method']}\n({name})"
                        for name, r in entries], rotation=20, ha="right")
    ax.set_xlim(-0.6, len(entries) - 0.4)
    ax.margins(y=0.25)
    ax.set_xlabel("method")
    ax.set_ylabel("largest stable dt (s)")
    ax.plot([], [], "o", color="0.3", markerfacecolor="none", markersize=12, markeredgewidth=2,
            label="predicted (stiffest\nmodes at t = 0)")
    ax.plot([], [], "o", color="0.3", markersize=10, label="measured (runs)")
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0)
    scenes = ", ".join(dict.fromkeys(_scene(f) for f in folders))
    ax.set_title(title or f"Step limits on {scenes}")
    caption = (f"The largest stable step of each method on {scenes}: predicted from the "
               "spectral radius of the method's step on the scene's stiffest modes at t = 0 "
               "(open), and measured by runs raised until one is unstable, then bisected "
               "(filled); the number above is measured / predicted.")
    return (fig, title or f"Step limits on {scenes}", caption,
            [os.path.relpath(os.path.join(f, "step_limit.csv")) for f in folders],
            provenance(folders[0], "step_limit"))


def figures(folders):
    return [Figure("step-limit", "step-limit", lambda title: _draw(folders, title))]
