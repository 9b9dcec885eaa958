"""Progress of a long run in a notebook or a terminal: one line, rewritten."""

import sys


class Line:
    """progress=True: "solve: 42 %" on one line of stdout, ended at 100 %."""

    def __init__(self, label):
        self.label = label
        self.last = -1

    def __call__(self, fraction):
        percent = int(100 * min(max(fraction, 0.0), 1.0))
        if percent == self.last:
            return
        self.last = percent
        sys.stdout.write(f"\r{self.label}: {percent:3d} %")
        if percent >= 100:
            sys.stdout.write("\n")
        sys.stdout.flush()


def callback(progress, label):
    """None for progress=False; a Line for True; the caller's own callable otherwise."""
    if progress is True:
        return Line(label)
    return progress or None
