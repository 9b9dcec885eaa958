#!/usr/bin/python3
"""report/plot_runs.py, as `stepwise plot` calls it: a figure from any run.

    plot_runs_check.py --stepwise BIN --source DIR

On the fixture folders (one of each kind, tests/report/fixtures/report) in
one call, every kind's figure is written as non-empty FILE_BASE-<kind>.pdf,
.svg and .png (200 dpi), one "figure:" line each, and no temporary is left.
On quick real runs of the built stepwise in folders with unusual names
(simulate, solve, stability with convergence), the figures of their kind
appear under DIR/plot by default, --title is the figure's title, --quiet
prints nothing, and one figure is FILE_BASE.* alone.  A folder that does
not exist, an empty one, and a report's top folder are refused with exit
status 2 and a message naming the folder and what was looked for.  Exit 77
(skip) without matplotlib."""

import argparse
import os
import subprocess
import sys
import tempfile

SKIP = 77
PYTHON = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
FIXTURE_KINDS = ["convergence-global", "convergence-local", "amplification", "instability",
                 "region", "work-precision", "step-limit", "energy", "snapshots-bouncing-balls",
                 "snapshots-energy-cloth", "motion-spring", "motion-stiff chain", "solution",
                 "phase", "method-lab", "stiffness-sweep"]


class Checks:
    def __init__(self):
        self.failures = []

    def check(self, holds, what):
        print(("ok:   " if holds else "FAIL: ") + what)
        if not holds:
            self.failures.append(what)

    def figure_files(self, base, what):
        """base.pdf, .svg and .png exist and are not empty; the PNG is at 200 dpi."""
        from PIL import Image
        missing = [f"{base}.{e}" for e in ("pdf", "svg", "png")
                   if not os.path.isfile(f"{base}.{e}") or os.path.getsize(f"{base}.{e}") == 0]
        self.check(not missing, f"{what}: {os.path.basename(base)}.{{pdf,svg,png}} written"
                   + (f" (missing or empty: {missing})" if missing else ""))
        if not missing:
            dpi = Image.open(f"{base}.png").info.get("dpi", (0, 0))
            self.check(round(dpi[0]) == 200, f"{what}: its PNG is at 200 dpi ({dpi[0]:.0f})")


def empty_folder(scratch):
    empty = os.path.join(scratch, "empty")
    os.makedirs(empty, exist_ok=True)
    return empty


def plot_runs(source, *arguments):
    return subprocess.run([PYTHON, os.path.join(source, "report", "plot_runs.py"), *arguments],
                          capture_output=True, text=True, timeout=300)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--stepwise", required=True)
    parser.add_argument("--source", required=True)
    args = parser.parse_args()
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        print("plot_runs_check: skipped, no matplotlib")
        return SKIP
    checks = Checks()
    fixtures = os.path.join(args.source, "tests", "report", "fixtures", "report")
    with tempfile.TemporaryDirectory() as scratch:
        # Every kind, from the fixtures, in one call
        base = os.path.join(scratch, "figures", "all")
        folders = [os.path.join(fixtures, e) for e in sorted(os.listdir(fixtures))]
        done = plot_runs(args.source, "--out", base, "--", *folders)
        checks.check(done.returncode == 0,
                     f"plot_runs on every fixture folder exits 0 ({done.stderr})")
        printed = done.stdout.splitlines()
        for kind in FIXTURE_KINDS:
            checks.figure_files(f"{base}-{kind}", kind)
            checks.check(f"figure: {base}-{kind}.{{pdf,svg,png}}" in printed,
                         f"{kind}: its line printed")
        checks.check(len(printed) == len(FIXTURE_KINDS),
                     f"one line per figure ({len(printed)} for {len(FIXTURE_KINDS)})")
        left = [n for n in os.listdir(os.path.dirname(base)) if ".tmp-" in n]
        checks.check(not left, f"no temporary left ({left})")

        # Real runs, in folders whose names say nothing of their kind
        def stepwise(*arguments):
            subprocess.run([args.stepwise, *arguments], check=True, timeout=300,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        spring = os.path.join(scratch, "my spring (rk4)")
        stepwise("simulate", os.path.join(args.source, "experiments", "scenes", "spring.toml"),
                 "--until", "1", "--quiet", "--out", spring)
        done = plot_runs(args.source, "--", spring)
        checks.check(done.returncode == 0, f"plot_runs on a simulate run exits 0 ({done.stderr})")
        for kind in ("energy", "motion"):
            checks.figure_files(os.path.join(spring, f"plot-{kind}"), "simulate into DIR/plot")

        solved = os.path.join(scratch, "Lösung 1")
        stepwise("solve", "--problem", "oscillator", "--method", "rk4", "--dt", "0.01",
                 "--frame-dt", "0.5", "--out", solved)
        done = plot_runs(args.source, "--out", os.path.join(scratch, "solved"), "--", solved)
        checks.check(done.returncode == 0, f"plot_runs on a solve run exits 0 ({done.stderr})")
        for kind in ("solution", "phase"):
            checks.figure_files(os.path.join(scratch, f"solved-{kind}"), "solve of two components")

        stable, orders = os.path.join(scratch, "x"), os.path.join(scratch, "2nd try")
        stepwise("stability", "--method", "euler,rk4", "--points", "8", "--out", stable)
        stepwise("convergence", "--problem", "dahlquist", "--method", "euler,heun", "--points", "4",
                 "--out", orders)
        base = os.path.join(scratch, "new folder", "slide")
        done = plot_runs(args.source, "--quiet", "--title", "My slide title", "--out", base, "--",
                         stable, orders)
        checks.check(done.returncode == 0 and done.stdout == "",
                     f"--quiet prints nothing and exits 0 ({done.stdout!r}, {done.stderr})")
        for kind in ("convergence-global", "amplification", "instability"):
            checks.figure_files(f"{base}-{kind}", f"{kind} of a run in an unusual folder")
        with open(f"{base}-amplification.svg", encoding="utf-8") as f:
            checks.check("My slide title" in f.read(), "--title replaces the figure's title")

        only = os.path.join(scratch, "one")
        done = plot_runs(args.source, "--quiet", "--out", only, "--",
                         os.path.join(fixtures, "work-precision"))
        checks.figure_files(only, "a single figure is FILE_BASE itself")

        # The same through `stepwise plot`, with its refusals: exit 2, nothing drawn
        done = subprocess.run([args.stepwise, "plot", solved, "--out",
                               os.path.join(scratch, "by stepwise")],
                              capture_output=True, text=True, timeout=300)
        checks.check(done.returncode == 0, f"stepwise plot exits 0 ({done.stderr})")
        for kind in ("solution", "phase"):
            checks.figure_files(os.path.join(scratch, f"by stepwise-{kind}"), "stepwise plot")
        for folder in (os.path.join(scratch, "no such"), empty_folder(scratch)):
            done = subprocess.run([args.stepwise, "plot", folder], capture_output=True, text=True,
                                  timeout=300)
            checks.check(done.returncode == 2 and folder in done.stderr,
                         f"stepwise plot refuses {os.path.basename(folder)!r} with exit 2, naming "
                         f"it ({done.returncode}: {done.stderr.strip()[:160]})")

        # Folders it cannot draw
        empty = empty_folder(scratch)
        for folder, says in ((os.path.join(scratch, "no such"), "no such folder"),
                             (empty, "looked for convergence (orders.csv"),
                             (fixtures, "hold runs: give those")):
            done = plot_runs(args.source, "--", folder)
            checks.check(done.returncode == 2 and folder in done.stderr and says in done.stderr,
                         f"{os.path.basename(folder)!r} refused with exit 2, naming it and "
                         f"saying '{says}' ({done.returncode}: {done.stderr.strip()[:160]})")
    print(f"plot_runs_check: {len(checks.failures)} failed" if checks.failures else
          "plot_runs_check: every check holds")
    return 1 if checks.failures else 0


if __name__ == "__main__":
    sys.exit(main())
