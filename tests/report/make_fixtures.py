#!/usr/bin/python3
"""Write the small run folders that the figure tests render (tests/report/fixtures/).

    make_fixtures.py --stepwise BIN --source DIR

One folder of each kind, as stepwise writes them but smaller than the
report's (fewer methods, frames and grid points), with numbers cut to 7
significant digits, no player.html, and paths relative to the source tree.
Folder names are the report's where it has them, and one is unusual, so
that detection by tables is tested too.  The runs include timings, so
after regenerating, regenerate the baseline images as well
(figures_baseline_check.py --update) and look at them."""

import argparse
import csv
import json
import math
import os
import shutil
import subprocess
import sys

SUITE_WP = "rk4,verlet,dopri5,cvode:bdf,cvode:adams,gsl:rk8pd,gsl:rkf45,gsl:msbdf,backward-euler"
DRIFT = ["euler", "symplectic-euler", "verlet", "rk4", "backward-euler"]
CHAIN = ["euler", "rk4", "symplectic-euler", "backward-euler", "linearized-backward-euler",
         "cvode:bdf"]
LAB = ["table:ralston", "table:ab3", "table:radau2a3"]
# A cloth small enough to commit (7 x 8 = 56 particles, a shape to see), falling from two corners
CLOTH = """# The report's cloth, 7 x 8, for the figure tests
dimension = 3
[gravity]
acceleration = [0.0, -9.81, 0.0]
[[cloths]]
rows = 7
columns = 8
corner = [0.0, 0.0, 0.0]
edge_u = [1.0, 0.0, 0.0]
edge_v = [0.0, 0.0, 1.0]
mass = 0.05
stiffness = 400.0
shear_stiffness = 150.0
damping = 0.02
pinned = [[0, 0], [0, 7]]
"""

# The stiffness sweep is a benchmark of minutes (stiff_scale_benchmark
# --sweep_out=DIR), so its fixture is one run's table as measured
SWEEP_CSV = """k,method,dt,steps,wall_seconds,stable,instability
50000,symplectic-euler,0.00031250000000000001,640,0.023782781999999999,true,""
50000,verlet,0.00031250000000000001,640,0.024586136000000001,true,""
50000,rk4,0.00031250000000000001,640,0.080514875,true,""
50000,linearized-backward-euler,0.01,20,0.39969431700000002,true,""
50000,backward-euler,0.01,20,1.22127144,true,""
500000,symplectic-euler,7.8125000000000002e-05,2560,0.096480018000000001,true,""
500000,verlet,7.8125000000000002e-05,2560,0.098668693000000002,true,""
500000,rk4,0.00015625,1280,0.161798358,true,""
500000,linearized-backward-euler,0.01,20,0.48375709700000002,false,"energy grew"
500000,backward-euler,0.01,20,3.2999494880000002,true,""
5000000,symplectic-euler,1.953125e-05,10240,0.381665898,true,""
5000000,verlet,1.953125e-05,10240,0.53857523699999998,true,""
5000000,rk4,3.9062500000000001e-05,5120,0.64259236099999995,true,""
5000000,linearized-backward-euler,0.01,20,0.43436502599999999,false,"energy grew"
5000000,backward-euler,0.01,20,14.615125087999999,true,""
50000000,symplectic-euler,9.7656250000000002e-06,20480,0.79687464399999997,true,""
50000000,verlet,9.7656250000000002e-06,20480,0.842541875,true,""
50000000,rk4,9.7656250000000002e-06,20480,2.5366821939999999,true,""
50000000,linearized-backward-euler,0.01,20,0.60974539500000002,false,"energy grew"
50000000,backward-euler,0.01,20,34.682916358,true,""
"""
SWEEP_JSON = '{\n  "experiment": "stiffness_sweep",\n  "command": "build/release/experiments/benchmarks/stiff_scale_benchmark --sweep_out=DIR",\n  "version": "0.2.0",\n  "date": "2026-12-16T16:23:58Z",\n  "parameters": {\n    "criterion": "stable: the run neither diverges nor fails and its total energy stays below E(0) + 10 S(0) (step_limit.hpp)",\n    "explicit_dt": "the largest stable of 1e-2 / 2^j, j = 0 ... 16",\n    "implicit_dt": "0.01",\n    "repeats": "3",\n    "scene": "the stiff cloth, 32 x 32, 10 g particles, shear 0.4 k",\n    "until": "0.2"\n  },\n  "results": {\n    "crossover_k": "0",\n    "crossover_k_unstable_allowed": "5e+07"\n  }\n}'


def compact(text):
    """A CSV field to 7 significant digits where it is a number with more."""
    try:
        value = float(text)
    except ValueError:
        return text
    return text if not math.isfinite(value) or len(text) <= 8 else f"{value:.7g}"


def tidy(folder, roots):
    """Cut numbers, drop the players, make the paths in JSON relative."""
    for path, _, files in os.walk(folder):
        for name in files:
            full = os.path.join(path, name)
            if name == "player.html":
                os.remove(full)
            elif name.endswith(".csv"):
                with open(full, newline="") as f:
                    rows = list(csv.reader(f))
                with open(full, "w", newline="") as f:
                    csv.writer(f, lineterminator="\n").writerows(
                        rows[:1] + [[compact(x) for x in row] for row in rows[1:]])
            elif name.endswith(".json"):
                with open(full) as f:
                    text = f.read()
                for root in roots:
                    text = text.replace(root + os.sep, "")
                with open(full, "w") as f:
                    f.write(text)


def springs_from_player(run, out):
    """springs.csv beside a folder of runs, as the report writes it, from a run's page."""
    with open(os.path.join(run, "player.html")) as f:
        page = f.read()
    start = page.index("const DATA = ") + len("const DATA = ")
    pairs = json.JSONDecoder().raw_decode(page[start:])[0]["springs"]
    with open(os.path.join(out, "springs.csv"), "w") as f:
        f.write("a,b\n" + "".join(f"{a},{b}\n" for a, b in zip(pairs[::2], pairs[1::2])))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--stepwise", required=True)
    parser.add_argument("--source", required=True)
    args = parser.parse_args()
    source = os.path.abspath(args.source)
    fixtures = os.path.join(source, "tests", "report", "fixtures")
    out = os.path.join(fixtures, "report")
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    scenes = os.path.join(source, "experiments", "scenes")

    def stepwise(*arguments):
        subprocess.run([args.stepwise, *arguments], check=True, stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL, timeout=300, cwd=source)

    def at(*parts):
        return os.path.join(out, *parts)

    stepwise("convergence", "--problem", "dahlquist", "--method", "euler,midpoint,heun,rk4,dopri5",
             "--points", "5", "--dt-max", "0.125", "--dt-min", "0.000244140625",
             "--tol-min", "1e-7", "--out", at("convergence-dahlquist"))
    stepwise("stability", "--method", "euler,midpoint,heun,rk4", "--kdt-min", "0.05",
             "--kdt-max", "3.2", "--points", "16", "--trajectory-kdt", "0.5,1,1.5,1.9,1.99,2.01",
             "--out", at("stability"))
    stepwise("stability", "--region", "--method", "euler,rk4,backward-euler", "--grid", "21",
             "--out", at("regions"))
    stepwise("work-precision", "--problem", "damped-oscillator", "--method", SUITE_WP,
             "--points", "4", "--tol-min", "1e-6", "--min-seconds", "0.001", "--quiet",
             "--out", at("work-precision"))
    stepwise("work-precision", "--scene", os.path.join(scenes, "spring.toml"),
             "--method", "rk4,verlet", "--points", "4", "--min-seconds", "0.001", "--quiet",
             "--out", at("wp on the spring scene"))
    for method in DRIFT:
        stepwise("simulate", os.path.join(scenes, "spring.toml"), "--method", method,
                 "--dt", "0.02", "--until", "2", "--output-every", "2", "--quiet",
                 "--out", at("energy-spring", method))
    springs_from_player(at("energy-spring", "rk4"), at("energy-spring"))
    cloth = os.path.join(fixtures, "cloth.toml")
    with open(cloth, "w") as f:
        f.write(CLOTH)
    for method in ("rk4", "verlet"):
        stepwise("simulate", cloth, "--method", method, "--dt", "1e-3", "--until", "0.6",
                 "--output-every", "100", "--quiet", "--out", at("energy-cloth", method))
    springs_from_player(at("energy-cloth", "rk4"), at("energy-cloth"))
    for method in CHAIN:
        step = ["--rtol", "1e-6", "--atol", "1e-9"] if method == "cvode:bdf" else ["--dt", "2e-3"]
        stepwise("simulate", os.path.join(scenes, "stiff_chain.toml"), "--method", method, *step,
                 "--until", "0.2", "--frame-dt", "0.01", "--quiet",
                 "--out", at("stiff-chain", method))
    springs_from_player(at("stiff-chain", "rk4"), at("stiff-chain"))
    stepwise("simulate", os.path.join(scenes, "bouncing_balls.toml"), "--method", "rk4",
             "--dt", "5e-4", "--until", "0.1", "--output-every", "50", "--quiet",
             "--out", at("bouncing-balls", "rk4"))
    springs_from_player(at("bouncing-balls", "rk4"), at("bouncing-balls"))
    stepwise("stability", "--region", "--method", ",".join(LAB), "--re-min", "-8", "--re-max", "2",
             "--im-min", "-5", "--im-max", "5", "--grid", "21", "--out", at("method-lab", "region"))
    stepwise("convergence", "--problem", "oscillator", "--method", ",".join(LAB), "--dt-max", "0.5",
             "--dt-min", "1e-3", "--points", "5", "--out", at("method-lab", "orders"))
    with open(at("method-lab", "orders", "orders.csv")) as f:
        names = [line.split(",")[1] for line in f.read().splitlines()[1:]]
    with open(at("method-lab", "method_lab.json"), "w") as f:
        json.dump({"methods": names}, f)
    stepwise("step-limit", os.path.join(scenes, "stiff_chain.toml"), "--method",
             "euler,symplectic-euler,rk4", "--until", "0.1", "--out", at("step-limit"))
    stepwise("solve", "--problem", "oscillator", "--method", "rk4", "--dt", "0.01",
             "--frame-dt", "0.25", "--out", at("solve-oscillator"))
    os.makedirs(at("stiffness-sweep"))
    with open(at("stiffness-sweep", "stiffness_sweep.csv"), "w") as f:
        f.write(SWEEP_CSV)
    with open(at("stiffness-sweep", "stiffness_sweep.json"), "w") as f:
        f.write(SWEEP_JSON + "\n")
    tidy(out, [out, source])
    print(f"make_fixtures: wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
