#!/usr/bin/python3
"""Check the report's figures as matplotlib objects and as files.

    figures_check.py --stepwise BIN --source DIR

Runs `stepwise report --quick --no-figures` into a scratch folder, then
renders it through make_figures.render() with a save() that inspects each
matplotlib figure before writing it: every visible axes has an x label (or
shares its x axis with one that has), the first has a y label, convergence and
work-precision axes are log-log, and the figures the issue lists are all
there.  What a slide needs is checked too: no line in the yellow that vanishes
on white, no two labelled lines of one axes alike (colour where the palette
has enough, else colour, marker and line style), at most 8 labels on an
energy axis, a main title clear of the panels' titles, the command that made
each figure, titles named after the tables' scene, and a stopped run's time
as its summary.json gives it.  A stability run at k dt = 2.01 must read
"1 - k dt = -1.01".  Then report/make_figures.py renders the folder for real
and every figure must exist as non-empty PDF, SVG and PNG files.  Exit 77
(skip) without matplotlib."""

import argparse
import json
import os
import subprocess
import sys
import tempfile

SKIP = 77
EXPECTED = ["convergence-global-dahlquist", "convergence-local-dahlquist", "euler-instability",
            "amplification", "stability-regions", "work-precision", "energy-spring",
            "energy-cloth", "stiff-chain", "snapshots-energy-cloth", "snapshots-bouncing-balls"]
INVISIBLE_YELLOW = "#f0e442"


def _labelled_lines(ax):
    return [line for line in ax.get_lines() if not line.get_label().startswith("_")]


def _slide_failures(name, fig, experiment):
    """What would spoil the figure on a slide."""
    import matplotlib.colors as colors
    from style import PALETTE
    failures = []
    if not experiment.get("command"):
        failures.append(f"{name}: no command to show after 'Made by'")
    fig.canvas.draw()  # lay it out, so that the titles have their places
    renderer = fig.canvas.get_renderer()
    suptitle = fig._suptitle
    for ax in fig.axes:
        if not ax.get_visible():
            continue
        for line in ax.get_lines():
            if colors.to_hex(line.get_color()) == INVISIBLE_YELLOW:
                failures.append(f"{name}: a line in {INVISIBLE_YELLOW}, invisible on white")
        lines = _labelled_lines(ax)
        if len(lines) <= len(PALETTE):
            looks = [colors.to_hex(line.get_color()) for line in lines]
        else:
            looks = [(colors.to_hex(line.get_color()), line.get_marker(), str(line.get_linestyle()),
                      str(line.get_markerfacecolor())) for line in lines]
        if len(set(looks)) != len(looks):
            failures.append(f"{name}: two lines look alike: {[l.get_label() for l in lines]}")
        if ax.get_yscale() == "symlog":
            low, high = ax.get_ylim()
            shown = [t for t in ax.get_yticks() if low <= t <= high]
            if len(shown) > 8:
                failures.append(f"{name}: {len(shown)} tick labels on its energy axis")
        if suptitle is not None and ax.title.get_text():
            # A third of the main title's height apart, at least
            gap = (suptitle.get_window_extent(renderer).y0
                   - ax.title.get_window_extent(renderer).y1)
            if gap < 0.3 * suptitle.get_fontsize() * fig.dpi / 72:
                failures.append(f"{name}: the main title touches the title '{ax.title.get_text()}'")
    return failures


def _stops_failures(out, seen_labels):
    """Each stopped run of the stiff chain is labelled with its summary's time."""
    failures = []
    folder = os.path.join(out, "stiff-chain")
    for method in sorted(os.listdir(folder)):
        path = os.path.join(folder, method, "summary.json")
        if not os.path.isfile(path):
            continue
        with open(path) as f:
            summary = json.load(f)
        if summary["status"] != "ok":
            expected = f"{method} ({summary['status']} at t = {summary['t_end_reached']:.6g} s"
            if not any(label.startswith(expected) for label in seen_labels.get("stiff-chain", [])):
                failures.append(f"stiff-chain: no label '{expected}'")
    return failures


def _instability_label_failures(stepwise, scratch):
    """k dt = 2.01 gives 1 - k dt = -1.01, to the digits k dt has."""
    import figures_stability
    folder = os.path.join(scratch, "stability-2.01")
    subprocess.run([stepwise, "stability", "--method", "euler", "--trajectory-kdt", "1.9,2.01",
                    "--points", "4", "--out", folder], check=True, timeout=120,
                   stdout=subprocess.DEVNULL)
    figure = next(f for f in figures_stability.figures([folder]) if f.kind == "instability")
    fig = figure.draw(None)[0]
    labels = [line.get_label() for line in _labelled_lines(fig.axes[0])]
    expected = "k dt = 2.01:  1 - k dt = -1.01"
    return [] if expected in labels else [f"euler-instability: no label '{expected}' in {labels}"]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--stepwise", required=True)
    parser.add_argument("--source", required=True)
    args = parser.parse_args()
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        print("figures_check: skipped, no matplotlib")
        return SKIP
    report_dir = os.path.join(args.source, "report")
    sys.path.insert(0, report_dir)
    import style
    import make_figures

    failures = []
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([args.stepwise, "report", "--quick", "--quiet", "--no-figures", "--out", out],
                       check=True, timeout=600)
        style.apply()
        seen = []
        seen_labels = {}

        def inspect(fig, name, title, caption, sources, experiment):
            import matplotlib.pyplot as plt
            seen.append(name)
            if not caption.strip():
                failures.append(f"{name}: no caption")
            for ax in fig.axes:
                if not ax.get_visible():
                    continue
                # small multiples label only the bottom row of a shared x axis
                shared = ax.get_shared_x_axes().get_siblings(ax)
                if not any(a.get_xlabel() for a in shared):
                    failures.append(f"{name}: an axes without an x label")
                if not ax.get_ylabel() and ax is fig.axes[0]:
                    failures.append(f"{name}: the first axes has no y label")
                if not ax.lines and not ax.collections and not ax.patches:
                    failures.append(f"{name}: an axes with nothing drawn")
                seen_labels.setdefault(name, []).extend(l.get_label() for l in _labelled_lines(ax))
            if name.startswith("convergence") or name == "work-precision":
                ax = fig.axes[0]
                if ax.get_xscale() != "log" or ax.get_yscale() != "log":
                    failures.append(f"{name}: not log-log")
            for scene in ("spring", "cloth"):
                if name == f"energy-{scene}" and scene not in fig.axes[0].get_title():
                    failures.append(f"{name}: its title '{fig.axes[0].get_title()}' does not "
                                    f"name the scene {scene} of its summary.json")
            failures.extend(_slide_failures(name, fig, experiment))
            plt.close(fig)

        make_figures.render(out, inspect)
        for name in EXPECTED:
            if name not in seen:
                failures.append(f"missing figure {name}")
        failures.extend(_stops_failures(out, seen_labels))
        with tempfile.TemporaryDirectory() as scratch:
            failures.extend(_instability_label_failures(args.stepwise, scratch))

        subprocess.run(["/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable,
                        os.path.join(report_dir, "make_figures.py"), out, "--quiet"],
                       check=True, timeout=600)
        with open(os.path.join(out, "figures", "figures.json")) as f:
            manifest = json.load(f)
        for figure in manifest:
            extensions = sorted(path.rsplit(".", 1)[1] for path in figure["files"])
            if extensions != ["pdf", "png", "svg"]:
                failures.append(f"{figure['name']}: files {extensions}")
            for path in figure["files"]:
                full = os.path.join(out, path)
                if not os.path.isfile(full) or os.path.getsize(full) == 0:
                    failures.append(f"{figure['name']}: {path} missing or empty")
        if not os.path.isfile(os.path.join(out, "index.html")):
            failures.append("no index.html")
        print(f"figures_check: {len(seen)} figures inspected, {len(manifest)} rendered")
    for failure in failures:
        print("FAILED:", failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
