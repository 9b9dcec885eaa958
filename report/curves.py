"""Curves on shared axes, drawn so that each stays visible.  A dense curve
gets a marker every few points, each curve at its own offset, so lines that
run together still show whose they are; a curve that lies on an earlier one
to plotting precision is drawn thin and dashed over it with small markers,
and its label says so: "identical to" where the numbers are the same (midpoint
and Heun on a linear problem), "drawn over" where they only look it."""

import numpy as np

DENSE = 20        # more points than this: markers at MARKS places, not at every point
MARKS = 8
COINCIDE = 0.004  # of the axis' span: about two pixels of a slide-sized axes


def _coincide(a, b, span):
    """'' when the curves part, else "identical to" or "drawn over"."""
    (xa, ya), (xb, yb) = a, b
    if len(xa) != len(xb) or not np.allclose(xa, xb, rtol=1e-9, atol=0):
        return ""
    both = np.isfinite(ya) & np.isfinite(yb)
    if not both.any() or (np.isfinite(ya) != np.isfinite(yb)).any():
        return ""
    gap = np.max(np.abs(ya[both] - yb[both]))
    return "identical to" if gap <= 1e-9 * span else "drawn over" if gap <= COINCIDE * span else ""


def draw(ax, curves):
    """Plot curves (dicts: name, x, y, label, look from style.looks()) on ax,
    whose scales must be set already: closeness is judged as drawn."""
    scaled = []
    for curve in curves:
        x = np.asarray(curve["x"], dtype=float)
        with np.errstate(all="ignore"):
            y = ax.yaxis.get_transform().transform(np.asarray(curve["y"], dtype=float))
        scaled.append((x, np.where(np.isfinite(y), y, np.nan)))
    values = np.concatenate([y[np.isfinite(y)] for _, y in scaled] or [np.zeros(0)])
    span = float(np.ptp(values)) if values.size else 0.0
    for i, (curve, points) in enumerate(zip(curves, scaled)):
        look, label = dict(curve["look"]), curve["label"]
        step = max(1, len(points[0]) // MARKS)
        if len(points[0]) > DENSE:
            look["markevery"] = (round(step * i / len(curves)) % step, step)
        for j in range(i):
            how = _coincide(scaled[j], points, span)
            if how:
                look.update(linestyle=(0, (3, 3)), linewidth=1.3, markersize=4.5)
                note = f"{how} {curves[j]['name']}"
                label = f"{label[:-1]}; {note})" if label.endswith(")") else f"{label} ({note})"
                break
        ax.plot(curve["x"], curve["y"], label=label, **look)
