#!/usr/bin/python3
"""Every figure, drawn from the committed fixture tables, against its baseline image.

    figures_baseline_check.py --source DIR [--update]

Renders tests/report/fixtures/report (one small run of each kind, see
make_fixtures.py) as the report does, and two overlays as plot_runs draws
them (two work-precision runs, two folders of scene runs), each as a PNG at
BASELINE_DPI in COLOURS colours (small enough to commit), and compares it
with tests/report/baselines/NAME.png by the
RMS of the pixel difference (matplotlib.testing.compare.compare_images), so
that any change to a figure is seen.  The tables are fixed, so the same
code draws the same pixels; a figure meant to change is regenerated with
--update, looked at, and committed.  A failing figure is kept with its
difference image in a folder the output names.  Exit 77 (skip) without
matplotlib."""

import argparse
import io
import os
import re
import shutil
import sys
import tempfile

SKIP = 77
BASELINE_DPI = 60
COLOURS = 64
TOLERANCE_RMS = 1.0  # of 255: the same tables and code draw the same pixels
# Figures that overlay several folders: their kinds and the folders
OVERLAYS = [(["work-precision"], ["work-precision", "wp on the spring scene"]),
            (["energy"], ["energy-spring", "stiff-chain"])]


def file_name(name):
    return re.sub(r"[^A-Za-z0-9._-]+", "_", name) + ".png"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--source", required=True)
    parser.add_argument("--update", action="store_true", help="write the baselines anew")
    args = parser.parse_args()
    try:
        from matplotlib.testing.compare import compare_images
    except ImportError:
        print("figures_baseline_check: skipped, no matplotlib")
        return SKIP
    sys.path.insert(0, os.path.join(args.source, "report"))
    import matplotlib.pyplot as plt
    from PIL import Image
    import figures
    import make_figures
    import run_kinds
    import style

    here = os.path.join(args.source, "tests", "report")
    fixtures = os.path.join(here, "fixtures", "report")
    baselines = os.path.join(here, "baselines")
    rendered = tempfile.mkdtemp(prefix="stepwise-baselines-")
    style.apply()
    drawn = []

    def save(fig, name, *_):
        drawn.append(file_name(name))
        png = io.BytesIO()
        fig.savefig(png, format="png", dpi=BASELINE_DPI)
        plt.close(fig)
        image = Image.open(png).convert("RGB").quantize(COLOURS, dither=Image.Dither.NONE)
        image.save(os.path.join(rendered, drawn[-1]), optimize=True)

    # Paths relative to the fixtures, as in the committed tables
    os.chdir(fixtures)
    make_figures.render(".", save)
    for kinds, folders in OVERLAYS:
        for function, group in figures.grouped([(f, run_kinds.detect(f)) for f in folders]):
            for figure in function(group):
                if figure.kind in kinds:
                    save(figure.draw(None)[0], f"overlay-{figure.kind}")

    failures = []
    if args.update:
        shutil.rmtree(baselines, ignore_errors=True)
        shutil.copytree(rendered, baselines)
        print(f"figures_baseline_check: wrote {len(drawn)} baselines into {baselines}")
    else:
        for name in drawn:
            expected = os.path.join(baselines, name)
            if not os.path.exists(expected):
                failures.append(f"{name}: no baseline (run with --update, look at it, commit it)")
                continue
            difference = compare_images(expected, os.path.join(rendered, name), TOLERANCE_RMS)
            if difference:
                rms = re.search(r"RMS Value: ([0-9.]+)", difference)
                failures.append(f"{name}: differs from its baseline by an RMS of "
                                f"{rms.group(1) if rms else '?'} (at most {TOLERANCE_RMS})")
        for name in sorted(set(os.listdir(baselines)) - set(drawn)):
            failures.append(f"{name}: a baseline of no figure drawn")
        print(f"figures_baseline_check: {len(drawn)} figures compared with their baselines")
    for failure in failures:
        print("FAILED:", failure)
    if failures:
        print(f"the figures drawn, with difference images, are kept in {rendered}")
    else:
        shutil.rmtree(rendered)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
