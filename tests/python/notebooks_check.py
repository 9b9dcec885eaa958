#!/usr/bin/python3
"""Runs every notebook of examples/notebooks/ headless (nbclient, the python3
kernel of ipykernel): every cell must run without error.  Exit 77 (skip)
without nbclient or ipykernel.

    notebooks_check.py --source DIR   (PYTHONPATH holding the built module)"""

import argparse
import glob
import importlib.util
import os
import sys
import tempfile

SKIP = 77


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--source", required=True)
    args = parser.parse_args()
    missing = [m for m in ("nbclient", "nbformat", "ipykernel") if importlib.util.find_spec(m) is None]
    if missing:
        print(f"notebooks_check: skipped, no {', '.join(missing)} "
              "(apt-get install python3-nbclient python3-ipykernel)")
        return SKIP
    import nbclient
    import nbformat
    notebooks = sorted(glob.glob(os.path.join(args.source, "examples", "notebooks", "*.ipynb")))
    failures = []
    for path in notebooks:
        notebook = nbformat.read(path, as_version=4)
        with tempfile.TemporaryDirectory() as folder:
            client = nbclient.NotebookClient(notebook, timeout=600, kernel_name="python3",
                                             resources={"metadata": {"path": folder}})
            try:
                client.execute()
                print(f"ok:   {os.path.basename(path)} ({len(notebook.cells)} cells)")
            except nbclient.exceptions.CellExecutionError as error:
                failures.append(path)
                print(f"FAIL: {os.path.basename(path)}\n{str(error)[-3000:]}")
    if not notebooks:
        failures.append("no notebooks found")
    print(f"notebooks_check: {len(failures)} failed" if failures else
          f"notebooks_check: all {len(notebooks)} notebooks ran")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
