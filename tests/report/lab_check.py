#!/usr/bin/python3
"""Open the lab (lab.html, stepwise's C++ compiled to WebAssembly) in headless
Chromium from file:// and check what a lecturer would rely on.

    lab_check.py --lab build/release/lab/lab.html --stepwise BIN --source DIR

- The page refers to nothing outside itself.
- ?selftest=ui: the page driven through its own controls: every shipped scene
  draws, the dt slider sets dt (and the link to the state holds it), two
  methods run side by side, an edited scene with an error shows its line and
  column, forward Euler on the spring at dt 0.1 shows the divergence banner
  with the time, and the Dahlquist panel gives forward Euler's R(-2.5) = -1.5.
- ?selftest=1: for several scenes and methods, N steps in pieces of 7 in the
  browser end where `stepwise simulate --until N*dt` ends (trajectory.csv's
  last frame, every position and velocity, and energy.csv's total) to 1e-12
  relative.

Exits 0 when every check holds, 1 when one fails, 77 (ctest's skip) when
Chromium is not installed or the page was not built (no emcc)."""

import argparse
import csv
import glob
import os
import re
import shutil
import sys
import tempfile

import browser_check
from browser_check import SKIP, Checks, chromium_dom, stepwise, verdict_in

# scene, method, dt, steps: explicit and implicit methods, 2D and 3D,
# springs with dampers, gravity and collisions
RUNS = [
    ("spring", "euler", 0.02, 50),
    ("chain", "rk4", 1e-3, 120),
    ("newtons_cradle", "verlet", 1e-4, 300),
    ("bouncing_balls", "heun", 1e-3, 100),
    ("stiff_chain", "backward-euler", 1e-2, 20),
    ("cloth", "linearized-backward-euler", 1e-2, 5),
    ("pendulum", "implicit-midpoint", 1e-2, 30),
]


def relative_difference(a, b):
    return abs(a - b) / max(abs(a), abs(b), 1e-300) if a != b else 0.0


def simulated_end(args, scratch, scene, method, dt, steps):
    """The last frame of `stepwise simulate`: positions then velocities, and the total energy."""
    out = os.path.join(scratch, f"{scene}-{method}")
    until = repr(steps * dt)  # the double the page computes as N * dt
    stepwise(args, ["simulate", os.path.join(args.source, "experiments", "scenes", scene + ".toml"),
                    "--method", method, "--dt", repr(dt), "--until", until, "--quiet", "--out", out])
    with open(os.path.join(out, "trajectory.csv")) as f:
        rows = list(csv.DictReader(f))
    last = [r for r in rows if r["t"] == rows[-1]["t"]]
    axes = [k for k in ("x", "y", "z") if k in rows[0]]
    positions = [float(r[k]) for r in last for k in axes]
    velocities = [float(r["v" + k]) for r in last for k in axes]
    with open(os.path.join(out, "energy.csv")) as f:
        energy = float(list(csv.DictReader(f))[-1]["total"])
    return positions + velocities, energy, float(rows[-1]["t"])


def check_ui(args, scratch, checks):
    verdict = verdict_in(chromium_dom("file://" + args.lab + "?selftest=ui", scratch), "selftest")
    checks.check(verdict.get("errors") == [], f"no script error ({verdict.get('errors')})")
    shipped = sorted(os.path.basename(p)[:-5]
                     for p in glob.glob(os.path.join(args.source, "experiments", "scenes", "*.toml")))
    scenes = verdict.get("scenes", {})
    checks.check(sorted(scenes) == shipped, f"the page offers every shipped scene ({sorted(scenes)})")
    for name, seen in scenes.items():
        checks.check(not seen["error"] and seen["pixels"] > 200,
                     f"{name} draws ({seen['pixels']} pixels not background; error {seen['error']!r})")
    checks.check(verdict.get("dt_after_slider") == 0.01,
                 f"the slider at 10^-2 sets dt = 0.01 ({verdict.get('dt_after_slider')})")
    checks.check("dt=0.01" in verdict.get("link", "") and "scene=spring" in verdict.get("link", ""),
                 f"the link holds the scene and dt ({verdict.get('link')})")
    side = verdict.get("side_by_side", {})
    checks.check(side.get("panels") == 2 and side.get("methods") == ["euler", "rk4"],
                 f"euler and rk4 run in two panels ({side})")
    checks.check(side.get("steps", [0])[0] > 0 and len(set(side.get("steps", []))) == 1,
                 f"both took the same steps ({side.get('steps')})")
    checks.check(all(p > 200 for p in side.get("pixels", [0])), "both panels draw")
    checks.check(side.get("differ") is True, "the two methods' states differ")
    checks.check(all(n > 1 for n in side.get("energy_points", [0])), "the energy plot has a line per method")
    edited = verdict.get("edited_error", {})
    checks.check(edited.get("line") == 4 and edited.get("column") == 8
                 and edited.get("text", "").startswith("edited.toml:4:8:"),
                 f"an edited scene with a negative mass is refused at 4:8 ({edited})")
    diverged = verdict.get("divergence", {})
    expected = f"diverged at t = {diverged.get('t_ended', float('nan')):.6g} s"
    checks.check(diverged.get("status") == "diverged" and expected in diverged.get("banner", ""),
                 f"forward Euler on the spring at dt 0.1 shows '{expected}' ({diverged.get('banner')!r})")
    dahlquist = verdict.get("dahlquist", {})
    checks.check(dahlquist.get("euler_R") == -1.5 and "forward Euler grows" in dahlquist.get("text", ""),
                 f"the Dahlquist panel at k dt = 2.5: R = -1.5, growth ({dahlquist.get('text')!r})")
    checks.check(dahlquist.get("pixels", 0) > 1000, "the Dahlquist panel draws")
    realtime = verdict.get("realtime", {})
    checks.check(realtime.get("steps") == realtime.get("expected") and realtime.get("expected", 0) > 0,
                 f"playing in real time, 0.5 s of clock takes 0.5 s / dt steps ({realtime})")
    # A link with a misspelt scene and a dt that is no number still opens, on
    # the spring at its own dt, and the self-test says it did not run what was asked
    bad = verdict_in(chromium_dom("file://" + args.lab + "?selftest=1&scene=sprng&method=euler&dt=abc&steps=3",
                                  scratch), "selftest")
    checks.check(bad.get("ok") is False and bad.get("errors") == [] and bad.get("steps") == 3
                 and bad.get("scene") == "spring" and bad.get("dt") == 0.02,
                 f"a link naming no shipped scene and dt=abc opens the spring at its dt 0.02, not ok ({bad})")


def check_same_numbers(args, scratch, checks):
    for scene, method, dt, steps in RUNS:
        query = f"?selftest=1&scene={scene}&method={method}&dt={dt!r}&steps={steps}&chunk=7"
        verdict = verdict_in(chromium_dom("file://" + args.lab + query, scratch), "selftest")
        what = f"{scene} with {method} at dt {dt}, {steps} steps"
        if not verdict.get("ok"):
            checks.check(False, f"{what}: the page ran it ({verdict})")
            continue
        state, energy, t = simulated_end(args, scratch, scene, method, dt, steps)
        checks.check(verdict["steps"] == steps and verdict["t"] == t,
                     f"{what}: t = {verdict['t']} as simulate's last frame {t}")
        if len(verdict["state"]) != len(state):
            checks.check(False, f"{what}: {len(verdict['state'])} state entries, simulate {len(state)}")
            continue
        worst = max(relative_difference(a, b) for a, b in zip(verdict["state"], state))
        # An entry that is zero in one is compared absolutely against the state's scale
        scale = max(abs(x) for x in state) or 1.0
        worst_abs = max(abs(a - b) for a, b in zip(verdict["state"], state)) / scale
        checks.check(worst_abs <= 1e-12,
                     f"{what}: the state equals simulate's to {worst_abs:.1e} of its scale "
                     f"(largest entry-wise relative difference {worst:.1e})")
        checks.check(relative_difference(verdict["energy"], energy) <= 1e-12,
                     f"{what}: the energy {verdict['energy']!r} equals simulate's {energy!r}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lab", required=True, help="the built lab.html")
    parser.add_argument("--stepwise", required=True, help="the built stepwise program")
    parser.add_argument("--source", default=os.path.join(os.path.dirname(__file__), "..", ".."))
    args = parser.parse_args()
    args.lab = os.path.abspath(args.lab)
    browser_check.CHROMIUM = shutil.which("chromium")
    if browser_check.CHROMIUM is None:
        print("SKIP: chromium is not installed (apt-get install chromium)")
        sys.exit(SKIP)
    if not os.path.isfile(args.lab):
        print(f"SKIP: {args.lab} was not built (Emscripten's emcc is missing: apt-get install emscripten)")
        sys.exit(SKIP)
    checks = Checks()
    with open(args.lab) as f:
        text = f.read()
    checks.check("/*STEPWISE_LAB_MODULE*/" not in text, "the module is assembled into the page")
    external = re.findall(r"(?:https?:|\bsrc\s*=|<link\b|@import|url\()", text, re.I)
    checks.check(not external, f"the page refers to nothing outside itself (found {external[:5]})")
    print(f"lab.html: {len(text) / 1e6:.2f} MB")
    scratch = tempfile.mkdtemp(prefix="stepwise-lab-")
    try:
        check_ui(args, scratch, checks)
        check_same_numbers(args, scratch, checks)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    checks.finish()


if __name__ == "__main__":
    main()
