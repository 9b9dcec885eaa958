"""What kind of run a folder holds, told by the tables in it and never by its
name, so that a run written anywhere gets the figures of its kind.

A folder may hold several kinds; a folder of scene runs is one whose
sub-folders are simulate runs (the report writes one per method)."""

import os

# kind: the groups of files it needs; one file of each group must be there
KINDS = {
    "convergence": [("orders.csv",), ("convergence.csv", "adaptive.csv")],
    "work-precision": [("work_precision.csv",)],
    "stability": [("stability.csv",), ("thresholds.csv",)],
    "region": [("region.csv",)],
    "step-limit": [("step_limit.csv",)],
    "simulate": [("summary.json",), ("energy.csv",), ("trajectory.csv",)],
    "solve": [("summary.json",), ("final_state.csv",)],
    "method-lab": [("method_lab.json",)],
    "stiffness-sweep": [("stiffness_sweep.csv",)],
}
SCENE_RUNS = "scene-runs"


def _has(folder, kind):
    return all(any(os.path.isfile(os.path.join(folder, name)) for name in group)
               for group in KINDS[kind])


def _sub_folders(folder):
    return [p for p in (os.path.join(folder, e) for e in sorted(os.listdir(folder)))
            if os.path.isdir(p)]


def scene_runs(folder):
    """The simulate runs in folder's sub-folders, sorted by name; none unless
    every sub-folder that holds a run holds a simulate run."""
    runs = []
    for path in _sub_folders(folder):
        kinds = [kind for kind in KINDS if _has(path, kind)]
        if kinds and kinds != ["simulate"]:
            return []
        if kinds:
            runs.append(path)
    return runs


def detect(folder):
    """The kinds of run whose tables are in folder, in the order of KINDS."""
    kinds = [kind for kind in KINDS if _has(folder, kind)]
    if scene_runs(folder):
        kinds.append(SCENE_RUNS)
    return kinds


def scan(out):
    """(folder, kinds) for out and each of its sub-folders that holds a run; the
    runs of a folder of scene runs are its own, not listed again."""
    kinds = detect(out)
    if SCENE_RUNS in kinds:
        return [(out, kinds)]
    found = [(out, kinds)] if kinds else []
    for folder in _sub_folders(out):
        kinds = detect(folder)
        if kinds:
            found.append((folder, kinds))
    return found


def folders_of(out, kind):
    """The folders of scan(out) that hold a run of `kind`."""
    return [folder for folder, kinds in scan(out) if kind in kinds]


def looked_for():
    """What detect() looks for, in words, for a message."""
    def group(names):
        return names[0] if len(names) == 1 else "one of " + ", ".join(names)
    parts = [f"{kind} ({' and '.join(group(g) for g in groups)})" for kind, groups in KINDS.items()]
    return "; ".join(parts + ["scene runs (sub-folders that are simulate runs)"])
