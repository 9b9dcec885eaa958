#!/usr/bin/python3
"""Render every figure whose tables exist in an output folder of `stepwise
report` (or of single experiments), as PDF (vector), SVG and PNG (200 dpi),
into OUT/figures/, with a manifest figures.json that the page reads.  Each
folder's kind is told by its tables (run_kinds.py), whatever its name.

    /usr/bin/python3 report/make_figures.py [--quiet] [--] report/out

Reads only the experiments' CSV and JSON files."""

import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import atomic_files  # noqa: E402

if __name__ == "__main__":
    atomic_files.guard_parent()  # before the slow imports: a parent may die during them

import style  # noqa: E402
import figures  # noqa: E402
import make_page  # noqa: E402
import run_kinds  # noqa: E402


def render(out, save):
    """Every figure of every run in out and its sub-folders, whatever their
    names, in the page's order of kinds, each passed to
    save(fig, name, title, caption, sources, provenance); a name that two
    folders' figures share gets the second folder's name."""
    names = set()
    order = list(figures.FIGURES)
    for folder, kinds in sorted(run_kinds.scan(out), key=lambda fk: min(map(order.index, fk[1]))):
        for function, folders in figures.grouped([(folder, kinds)]):
            for figure in function(folders):
                name = figure.name
                if name in names:
                    name = f"{name}-{os.path.basename(os.path.normpath(folder))}"
                names.add(name)
                fig, title, caption, sources, experiment = figure.draw(None)
                save(fig, name, title, caption, sources, experiment)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", help="the output folder of the experiments")
    parser.add_argument("--quiet", action="store_true")
    args = parser.parse_args()
    if not os.path.isdir(args.out):
        sys.exit(f"make_figures: no folder {args.out}")
    style.apply()
    figure_dir = os.path.join(args.out, "figures")
    os.makedirs(figure_dir, exist_ok=True)

    manifest = []

    def save(fig, name, title, caption, sources, experiment):
        import matplotlib.pyplot as plt
        files = []
        for extension in ("pdf", "svg", "png"):
            path = os.path.join(figure_dir, f"{name}.{extension}")
            atomic_files.replace_atomically(path, lambda file: fig.savefig(
                file, format=extension, dpi=200 if extension == "png" else None))
            files.append(os.path.relpath(path, args.out))
        plt.close(fig)
        manifest.append({"name": name, "title": title, "caption": caption, "files": files,
                         "sources": sources, "experiment": experiment})
        if not args.quiet:
            print(f"figure: {os.path.join(figure_dir, name)}.{{pdf,svg,png}}")

    render(args.out, save)
    atomic_files.replace_atomically(os.path.join(figure_dir, "figures.json"),
                                    lambda file: json.dump(manifest, file, indent=2), mode="w")
    make_page.write_page(args.out, manifest)
    if not args.quiet:
        print(f"figures: {len(manifest)} in {figure_dir}")


if __name__ == "__main__":
    atomic_files.end_by_signals(main)
