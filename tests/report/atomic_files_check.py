#!/usr/bin/python3
"""report/atomic_files.py: a file replaced whole or not at all, through a fresh
temporary that follows no link planted beside it, and none left behind by a
SIGTERM at any moment of a write.

    /usr/bin/python3 tests/report/atomic_files_check.py --source SOURCE_DIR"""

import argparse
import os
import random
import signal
import subprocess
import sys
import tempfile
import time

# A renderer that replaces one file over and over, ended by SIGTERM at a
# random moment: 150 runs left a temporary 9 times when SIGTERM could land
# inside mkstemp, after the file existed and before its name was known
WRITER = """
import sys
sys.path.insert(0, {report!r})
import atomic_files
def main():
    while True:
        atomic_files.replace_atomically({target!r}, lambda f: f.write(b"x" * 100))
atomic_files.end_by_signals(main)
"""
SIGTERM_RUNS = 150


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--source", required=True)
    args = parser.parse_args()
    sys.path.insert(0, os.path.join(args.source, "report"))
    import atomic_files

    failures = []

    def check(condition, what):
        if not condition:
            failures.append(what)

    with tempfile.TemporaryDirectory() as folder:
        # The old fixed name .index.html.tmp, planted as a link to a victim: not followed
        victim = os.path.join(folder, "victim.txt")
        with open(victim, "w") as f:
            f.write("keep me\n")
        os.symlink(victim, os.path.join(folder, ".index.html.tmp"))
        target = os.path.join(folder, "index.html")
        atomic_files.replace_atomically(target, lambda f: f.write("page\n"), mode="w")
        check(open(victim).read() == "keep me\n", "a planted link was followed")
        check(open(target).read() == "page\n", "the file was not written")
        # A write that fails leaves the old file and no temporary
        def fail(f):
            f.write("half")
            raise RuntimeError("disk full")
        try:
            atomic_files.replace_atomically(target, fail, mode="w")
        except RuntimeError:
            pass
        check(open(target).read() == "page\n", "a failed write replaced the file")
        left = [n for n in os.listdir(folder) if n.startswith(".index.html.tmp-")]
        check(not left, f"temporaries left behind: {left}")
        # Each write has a fresh random temporary: two writers never share one
        names = set()
        for _ in range(2):
            atomic_files.replace_atomically(target, lambda f: names.update(
                n for n in os.listdir(folder) if n.startswith(".index.html.tmp-")), mode="w")
        check(len(names) == 2, "the temporary names repeat")

    with tempfile.TemporaryDirectory() as folder:
        writer = WRITER.format(report=os.path.join(args.source, "report"),
                               target=os.path.join(folder, "figure.svg"))
        leaks = 0
        for _ in range(SIGTERM_RUNS):
            process = subprocess.Popen([sys.executable, "-c", writer], stderr=subprocess.DEVNULL)
            time.sleep(0.12 + 0.05 * random.random())  # past the import, into the writes
            process.send_signal(signal.SIGTERM)
            process.wait(timeout=30)
            left = [n for n in os.listdir(folder) if ".tmp-" in n]
            leaks += bool(left)
            for name in left:
                os.remove(os.path.join(folder, name))
        check(leaks == 0, f"SIGTERM left a temporary in {leaks} of {SIGTERM_RUNS} runs")
    for failure in failures:
        print("atomic_files_check: FAILED:", failure)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
