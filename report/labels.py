"""Text in figures: numbers to the digits they need, and titles and labels
taken from the tables (scene, problem, method, step), never assumed."""

import os
from collections import Counter


def decimal(x):
    """x to the digits it was given with: 1.8999999999999999 is 1.9, 2.01 stays 2.01."""
    return f"{x:.10g}"


def places(text):
    """Digits after the decimal point of a number as written."""
    return len(text.split(".")[1]) if "." in text and "e" not in text else 0


def difference(a, b):
    """a - b to the places of the more precise of them: 1 - 2.01 is -1.01."""
    text = f"{a - b:.{max(places(decimal(a)), places(decimal(b)))}f}"
    return text[1:] if text.startswith("-") and float(text) == 0 else text


def seconds(t):
    """A time with enough significant digits to tell 0.275 s from 0.25 s."""
    return f"{t:.6g} s"


def scene_name(summary):
    """The scene's name: summary.json's name, else its file's stem."""
    if summary.get("name"):
        return summary["name"]
    stem = os.path.splitext(os.path.basename(summary.get("scene", "") or "scene"))[0]
    return stem.replace("_", " ")


def scene_title(summary):
    """The scene's description where summary.json has one, else its name."""
    return summary.get("description") or scene_name(summary)


def _step(summary):
    if summary.get("dt") is not None:
        return f"dt = {decimal(summary['dt'])} s"
    if summary.get("rtol") is not None:
        return f"rtol = {decimal(summary['rtol'])}"
    return ""


def steps(summaries):
    """The step of runs for a title, and for each run what its label must add.
    The title has the step most runs share and names up to two runs at
    another ("dt = 0.002 s; cvode:bdf at rtol = 1e-06"); beyond that, those
    runs' labels carry their own step."""
    texts = [_step(s) for s in summaries]
    counts = Counter(t for t in texts if t)
    if not counts:
        return "", [""] * len(texts)
    common = counts.most_common(1)[0][0]
    others = [i for i, t in enumerate(texts) if t and t != common]
    if len(others) <= 2:
        named = [f"{summaries[i].get('method', '?')} at {texts[i]}" for i in others]
        return "; ".join([common] + named), [""] * len(texts)
    return common, ["" if t == common else t for t in texts]


def distinct_names(paths):
    """Short names for folders: each one's last part, with as many parent parts
    as it takes for no two to be the same."""
    parts = [os.path.normpath(os.path.abspath(p)).split(os.sep) for p in paths]
    depth = 1
    while True:
        names = ["/".join(p[-depth:]) for p in parts]
        if len(set(names)) == len(names) or depth >= max(len(p) for p in parts):
            return names
        depth += 1
