"""One look for every figure: slide-sized fonts and lines, a colour-blind-safe
palette, and for each method a colour, marker and line style that are the
same in every figure and never repeated within one."""

import hashlib
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import FixedLocator, NullLocator  # noqa: E402

# Okabe & Ito, "Color Universal Design" (2008), without its yellow (#F0E442),
# which vanishes on white; then Paul Tol's wine and indigo, which stay as far
# from these under every common colour-vision deficiency as they are from
# each other.
PALETTE = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000",
           "#882255", "#332288"]
MARKERS = ["o", "s", "^", "D", "v", "P", "X", "*", "<", ">", "h", "p"]
# A method drawn twice in one figure (two runs of it): hollow markers and these lines
REPEAT_LINESTYLES = [":", (0, (6, 2, 1, 2)), (0, (1, 4)), (0, (8, 3))]

# (colour, marker) of the methods the report shows side by side.  No colour
# repeats within any of its figures: the convergence, energy and stiff-chain
# methods, the nine of work-precision and the six of the regions.
_FIXED = {
    "euler": (1, "o"),
    "symplectic-euler": (2, "s"),
    "midpoint": (4, "^"),
    "heun": (3, "D"),
    "rk4": (0, "v"),
    "verlet": (5, "P"),
    "dopri5": (6, "X"),
    "backward-euler": (7, "*"),
    "implicit-midpoint": (4, "<"),
    "trapezoidal": (5, ">"),
    "linearized-backward-euler": (3, "h"),
    "cvode:bdf": (8, "s"),
    "cvode:adams": (2, "o"),
    "gsl:rk8pd": (3, "^"),
    "gsl:rkf45": (4, "D"),
    "gsl:msbdf": (1, "P"),
    "gsl:msadams": (7, "v"),
    "gsl:rk4": (2, "X"),
    "gsl:bsimp": (6, "*"),
}


def _linestyle(method):
    """Solid for our methods and method files, dashed for SUNDIALS, dash-dot for GSL."""
    if method.startswith(("cvode:", "arkode:")):
        return "--"
    return "-." if method.startswith("gsl:") else "-"


def _look(colour, marker, linestyle):
    return {"color": PALETTE[colour], "marker": marker, "linestyle": linestyle}


def looks(methods):
    """The looks of the methods one figure draws, in order (a method may come
    more than once, for several runs of it).  Methods of the fixed table keep
    their look; any other takes, from where its name's hash points, a colour
    no other method of the figure has, else a (colour, marker) pair none has.
    A repeated method keeps its colour and marker, hollow, on another line."""
    taken = {(_FIXED[m][0], _FIXED[m][1], _linestyle(m)) for m in methods if m in _FIXED}
    first = {}
    for method in dict.fromkeys(methods):
        if method in _FIXED:
            first[method] = _FIXED[method]
            continue
        digest = int(hashlib.sha1(method.encode()).hexdigest(), 16)
        used = {c for c, _, _ in taken}
        colours = [(digest + i) % len(PALETTE) for i in range(len(PALETTE))]
        colours = [c for c in colours if c not in used] + [c for c in colours if c in used]
        markers = [MARKERS[(digest // 7 + i) % len(MARKERS)] for i in range(len(MARKERS))]
        linestyle = _linestyle(method)
        colour, marker = next((c, m) for c in colours for m in markers
                              if (c, m, linestyle) not in taken)
        taken.add((colour, marker, linestyle))
        first[method] = (colour, marker)
    result, seen = [], {}
    for method in methods:
        colour, marker = first[method]
        repeat = seen.get(method, 0)
        seen[method] = repeat + 1
        look = _look(colour, marker, _linestyle(method))
        if repeat:
            look.update(linestyle=REPEAT_LINESTYLES[(repeat - 1) % len(REPEAT_LINESTYLES)],
                        markerfacecolor="white")
        result.append(look)
    return result


def sparse_symlog_ticks(ax, linthresh, most=8):
    """At most `most` labelled ticks on a symlog y axis: 0 and every s-th
    decade outwards on each side, s as small as allows; with s > 1 the
    decades start s from linthresh, which would crowd the 0."""
    lo, hi = ax.get_ylim()
    k0 = round(math.log10(linthresh))
    up = list(range(k0, math.floor(math.log10(hi)) + 1)) if hi > linthresh else []
    down = list(range(k0, math.floor(math.log10(-lo)) + 1)) if lo < -linthresh else []

    def every(decades, stride):
        return decades[::stride] if stride == 1 else decades[stride::stride]
    stride = 1
    while 1 + len(every(up, stride)) + len(every(down, stride)) > most:
        stride += 1
    ticks = sorted([-(10.0 ** k) for k in every(down, stride)] + [0.0]
                   + [10.0 ** k for k in every(up, stride)])
    ax.yaxis.set_major_locator(FixedLocator(ticks))
    ax.yaxis.set_minor_locator(NullLocator())
    ax.set_ylim(lo, hi)


def apply():
    plt.rcParams.update({
        "figure.figsize": (8.0, 5.6),
        "font.size": 15,
        "axes.titlesize": 16,
        "axes.labelsize": 16,
        "legend.fontsize": 12,
        "xtick.labelsize": 13,
        "ytick.labelsize": 13,
        "lines.linewidth": 2.2,
        "lines.markersize": 7,
        "axes.grid": True,
        "grid.alpha": 0.3,
        "savefig.bbox": "tight",
        "svg.fonttype": "none",
        "svg.hashsalt": "stepwise",
        "pdf.fonttype": 42,
    })
