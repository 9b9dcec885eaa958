#!/usr/bin/python3
"""Draw the figures that fit the tables of run folders, whatever their names.

As FILE_BASE.pdf, .svg and .png (200 dpi); `stepwise plot` calls it:

    /usr/bin/python3 report/plot_runs.py [--quiet] [--out FILE_BASE] [--title TEXT] -- DIR [DIR...]

Folders of the same kind share a figure where they share its axes, each
labelled by its folder's name.  One figure is FILE_BASE.*; several are
FILE_BASE-<kind>.* (FILE_BASE defaults to DIR/plot in the first folder, and
a FILE_BASE that is a folder means FILE_BASE/plot).
Prints "figure: FILE_BASE[-kind].{pdf,svg,png}" per figure unless --quiet.
Exit status 0 when every figure is written; 2 when a folder does not exist
or holds no table of a run it knows (stderr names it and what was looked
for); 1 when a table cannot be read as its kind (stderr names the folder).
Ended by a signal, it removes its unfinished file and ends by that signal."""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import atomic_files  # noqa: E402
import run_kinds  # noqa: E402

BAD_INPUT = 2


def _refuse(message):
    sys.stderr.write(f"plot_runs: {message}\n")
    sys.exit(BAD_INPUT)


def _kinds(folder):
    """The kinds of run in folder, or the reason there is nothing to draw."""
    if not os.path.isdir(folder):
        _refuse(f"{folder}: no such folder")
    kinds = run_kinds.detect(folder)
    if not kinds:
        below = [os.path.basename(f) for f, _ in run_kinds.scan(folder)]
        named = ", ".join(below[:4]) + (", ..." if len(below) > 4 else "")
        hint = (f" (its sub-folders {named} hold runs: give those, or render them all with "
                "report/make_figures.py)" if below else "")
        _refuse(f"{folder}: no table of a run it knows{hint}; looked for {run_kinds.looked_for()}")
    if kinds == ["solve"] and not os.path.isfile(os.path.join(folder, "trajectory.csv")):
        _refuse(f"{folder}: a solve run without trajectory.csv (t and one column per component): "
                "final_state.csv alone has nothing to draw")
    return kinds


def _or_fail(folders, step, *arguments):
    """step(*arguments), or exit 1 naming the folders whose tables it could not read."""
    try:
        return step(*arguments)
    except (KeyError, IndexError, ValueError, OSError) as error:
        sys.exit(f"plot_runs: {', '.join(folders)}: the tables cannot be drawn "
                 f"({type(error).__name__}: {error})")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folders", nargs="+", metavar="DIR", help="run folders")
    parser.add_argument("--out", metavar="FILE_BASE",
                        help="the figure files without extension (default: DIR/plot)")
    parser.add_argument("--title", help="the main title, in place of the one from the tables")
    parser.add_argument("--quiet", action="store_true", help="print nothing when it succeeds")
    args = parser.parse_args()
    found = [(folder, _kinds(folder)) for folder in args.folders]

    import figures  # the slow imports, once the folders are known to be runs
    import matplotlib.pyplot as plt
    import style
    style.apply()
    drawn = [(folders, figure) for function, folders in figures.grouped(found)
             for figure in _or_fail(folders, function, folders)]
    base = args.out or os.path.join(args.folders[0], "plot")
    if os.path.isdir(base):  # a folder given as --out: the files go in it
        base = os.path.join(base, "plot")
    os.makedirs(os.path.dirname(os.path.abspath(base)), exist_ok=True)
    used = set()
    for folders, figure in drawn:
        stem = base if len(drawn) == 1 else f"{base}-{figure.kind.replace(os.sep, '-')}"
        while stem in used:
            stem += "-2"
        used.add(stem)
        fig = _or_fail(folders, figure.draw, args.title)[0]
        for extension in ("pdf", "svg", "png"):
            atomic_files.replace_atomically(f"{stem}.{extension}", lambda file: fig.savefig(
                file, format=extension, dpi=200 if extension == "png" else None))
        plt.close(fig)
        if not args.quiet:
            print(f"figure: {stem}.{{pdf,svg,png}}")


if __name__ == "__main__":
    atomic_files.guard_parent()
    atomic_files.end_by_signals(main)
