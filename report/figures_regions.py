"""Stability regions in the complex plane: where the measured growth per
step on y' = lambda y is at most 1 (filled), with the theoretical boundary
|R(z)| = 1 drawn over it where R is known, and a multistep method's
boundary locus (locus.csv)."""

import math
import os

import matplotlib.pyplot as plt
import numpy as np

from figure_spec import Figure
from labels import distinct_names
from style import looks
from tables import by_method, number, provenance, read_csv, rows_of


def _grid(rows, column):
    re = sorted({number(r["re_z"]) for r in rows})
    im = sorted({number(r["im_z"]) for r in rows})
    index_re = {v: i for i, v in enumerate(re)}
    index_im = {v: j for j, v in enumerate(im)}
    values = np.full((len(im), len(re)), np.nan)
    for r in rows:
        values[index_im[number(r["im_z"])], index_re[number(r["re_z"])]] = number(r[column])
    return np.array(re), np.array(im), values


def _draw(folders, title):
    names = distinct_names(folders) if len(folders) > 1 else [None]
    panels = []  # (panel title, method, region rows, locus rows)
    for folder, name in zip(folders, names):
        loci = by_method(rows_of(os.path.join(folder, "locus.csv")))
        for method, group in by_method(read_csv(os.path.join(folder, "region.csv"))).items():
            panels.append((method if name is None else f"{method} ({name})", method, group,
                           loci.get(method)))
    count = len(panels)
    columns = min(3, count)
    rows_n = math.ceil(count / columns)
    fig, axes = plt.subplots(rows_n, columns, figsize=(4.6 * columns, 4.2 * rows_n + 0.6),
                             squeeze=False, sharex=True, sharey=True, layout="constrained")
    for ax, (panel, method, group, locus), look in zip(
            axes.flat, panels, looks([p[1] for p in panels])):
        re, im, growth = _grid(group, "growth")
        colour = look["color"]
        ax.contourf(re, im, np.where(growth <= 1.0, 1.0, 0.0), levels=[0.5, 1.5],
                    colors=[colour], alpha=0.35)
        ax.contour(re, im, growth, levels=[1.0], colors=[colour], linewidths=2.2)
        _, _, theory = _grid(group, "theory")
        if np.isfinite(theory).any():
            ax.contour(re, im, theory, levels=[1.0], colors=["black"], linewidths=1.3,
                       linestyles="--")
        if locus:
            # The multistep boundary locus, which the region's boundary lies on
            ax.plot([number(r["re_z"]) for r in locus], [number(r["im_z"]) for r in locus],
                    color="black", linewidth=0.9, linestyle=":")
            ax.set_xlim(re[0], re[-1])
            ax.set_ylim(im[0], im[-1])
        ax.axhline(0, color="0.5", linewidth=0.8)
        ax.axvline(0, color="0.5", linewidth=0.8)
        ax.set_aspect("equal")
        ax.set_title(panel)
    for ax in axes.flat[count:]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("Re(z),  z = λ dt")
    for ax in axes[:, 0]:
        ax.set_ylabel("Im(z)")
    fig.suptitle(title or "Stability regions: measured (filled), |R(z)| = 1 (dashed)")
    caption = ("Where each method does not grow on y' = λy: the filled area is measured by "
               "stepping the real 2x2 system [[a, -b], [b, a]] (z = a + ib at dt = 1) and "
               "keeping the points with growth per step <= 1; the dashed black curve is "
               "the theoretical boundary |R(z)| = 1 (for a multistep method, where the "
               "largest root of rho - z sigma has modulus 1, with its boundary locus "
               "rho(e^it)/sigma(e^it) dotted). Explicit methods have bounded "
               "regions, so a stiff eigenvalue (far left) forces a small dt; A-stable "
               "methods contain the whole left half-plane.")
    return (fig, title or "Stability regions in the complex plane", caption,
            [os.path.relpath(os.path.join(f, "region.csv")) for f in folders],
            provenance(folders[0], "region"))


def figures(folders):
    return [Figure("region", "stability-regions", lambda title: _draw(folders, title))]
