"""What the module's runs return: arrays as NumPy arrays, tables as rows of
dicts, and, where pandas is installed, as DataFrames."""

import csv
import io
import json


def _pandas():
    try:
        import pandas
    except ImportError as missing:
        raise ImportError("a DataFrame needs pandas: apt-get install python3-pandas") from missing
    return pandas


def _number(text):
    """A CSV cell as a float where it is one ("inf" and "nan" included), else the text."""
    try:
        return float(text)
    except ValueError:
        return text


class Table:
    """One CSV file of an experiment: .rows (a list of dicts), .columns (their names),
    table["name"] (a column: a NumPy array where every cell is a number), .frame()."""

    def __init__(self, name, text):
        self.name = name
        reader = csv.DictReader(io.StringIO(text))
        self.columns = list(reader.fieldnames or [])
        self.rows = [{k: _number(v) for k, v in row.items()} for row in reader]
        self.text = text

    def __getitem__(self, column):
        import numpy
        if column not in self.columns:
            raise KeyError(f"{self.name} has no column '{column}'; its columns are "
                           + ", ".join(self.columns))
        values = [row[column] for row in self.rows]
        if all(isinstance(v, float) for v in values):
            return numpy.array(values, dtype=float)
        return values

    def __len__(self):
        return len(self.rows)

    def frame(self):
        """The table as a pandas DataFrame (pandas must be installed)."""
        return _pandas().read_csv(io.StringIO(self.text))

    def __repr__(self):
        return f"<stepwise table {self.name}: {len(self.rows)} rows of {', '.join(self.columns)}>"


class Tables:
    """The files of one experiment, as the command line writes them: each CSV
    file as an attribute of its name (tables.orders, tables.work_precision),
    its JSON summary as .summary, the raw texts as .files."""

    def __init__(self, experiment, files):
        self.experiment = experiment
        self.files = dict(files)
        self.tables = {}
        self.summary = {}
        for name, text in self.files.items():
            if name.endswith(".csv"):
                self.tables[name[:-4]] = Table(name, text)
            elif name.endswith(".json"):
                self.summary[name[:-5]] = json.loads(text)

    def __getattr__(self, name):
        tables = self.__dict__.get("tables", {})
        if name in tables:
            return tables[name]
        raise AttributeError(f"{self.experiment} wrote no {name}.csv; it wrote "
                             + ", ".join(sorted(self.__dict__.get("files", {}))))

    def __repr__(self):
        return f"<stepwise {self.experiment}: {', '.join(sorted(self.files))}>"


class Run:
    """One solve: .t (frames), .y (frames x components), .status, .message,
    .stats (steps, rhs_evals, jacobian_evals, ...), and for a named problem
    .components, .reference, .max_error, .invariants and .warnings."""

    def __init__(self, raw):
        self.__dict__.update(raw)

    def frame(self):
        """t and each component as a pandas DataFrame."""
        pandas = _pandas()
        names = getattr(self, "components", [f"y{i}" for i in range(self.y.shape[1])])
        data = {"t": self.t, **{name: self.y[:, i] for i, name in enumerate(names)}}
        return pandas.DataFrame(data)

    def __repr__(self):
        return (f"<stepwise solve: {getattr(self, 'problem', 'python function')} with "
                f"{self.method}, {self.status}, {len(self.t)} frames>")


class Simulation:
    """One simulated scene: .t (frames), .x and .v (frames x particles x
    dimension, every particle in scene order), .energy (kinetic, gravity,
    spring, collision, total: arrays over the frames), .status, .message,
    .effects, .stats and .warnings."""

    def __init__(self, raw):
        self.__dict__.update(raw)

    def frame(self):
        """t and the energies as a pandas DataFrame."""
        return _pandas().DataFrame({"t": self.t, **self.energy})

    def __repr__(self):
        return (f"<stepwise simulate with {self.method}: {self.status}, {len(self.t)} frames of "
                f"{self.x.shape[1]} particles>")
