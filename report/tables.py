"""Reading the experiments' tables: CSV rows as dicts, numbers as floats."""

import csv
import json
import math
import os


def read_csv(path):
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def rows_of(path):
    """The rows of a table that may be absent: none then."""
    return read_csv(path) if os.path.exists(path) else []


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


def read_json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def provenance(folder, experiment):
    """The provenance JSON an experiment wrote beside its tables ({} if none)."""
    path = os.path.join(folder, f"{experiment}.json")
    return read_json(path) if os.path.exists(path) else {}


def by_method(rows):
    """Rows grouped by their method column, in first-seen order."""
    groups = {}
    for row in rows:
        groups.setdefault(row["method"], []).append(row)
    return groups
