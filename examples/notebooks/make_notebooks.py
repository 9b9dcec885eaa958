#!/usr/bin/python3
"""Writes the three notebooks of this folder from the cells below (outputs
empty: the test suite runs them, tests/python/notebooks_check.py).

    /usr/bin/python3 examples/notebooks/make_notebooks.py"""

import os

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

HERE = os.path.dirname(os.path.abspath(__file__))

SETUP = """import numpy as np
import matplotlib.pyplot as plt
import stepwise
print(stepwise.__version__)"""

ORDERS = [
    new_markdown_cell("# The order of the textbook methods, and forward Euler's instability\n\n"
                      "One step of a method of order p makes an error of order dt^(p+1); over a "
                      "fixed time T the errors add up to order dt^p. The convergence experiment "
                      "measures both and fits the slope of log(error) against log(dt)."),
    new_code_cell(SETUP),
    new_code_cell("""result = stepwise.convergence("dahlquist", ["euler", "midpoint", "heun", "rk4"])
for row in result.orders.rows:
    print(f"{row['method']:10s} expected {row['expected_order']:.0f}  "
          f"global {row['global_order']:.2f}  local {row['local_order']:.2f}")"""),
    new_code_cell("""errors = result.convergence
fig, ax = plt.subplots()
for method in ["euler", "midpoint", "heun", "rk4"]:
    rows = [r for r in errors.rows if r["method"] == method]
    ax.loglog([r["dt"] for r in rows], [r["global_error"] for r in rows], "o-", label=method)
ax.set_xlabel("dt"); ax.set_ylabel("global error at T"); ax.legend();"""),
    new_markdown_cell("The same figures as `stepwise plot`, as matplotlib objects to restyle:"),
    new_code_cell("""figures = stepwise.plot(result)
figures[0].axes[0].set_title("My lecture's title")
figures[0]"""),
    new_markdown_cell("## Forward Euler on x' = -k x\n\nOne step multiplies x by 1 - k dt: the "
                      "solution decays while |1 - k dt| < 1, flips sign beyond k dt = 1 and grows "
                      "beyond k dt = 2."),
    new_code_cell("""stability = stepwise.stability(["euler", "heun", "rk4"], k=10.0)
for row in stability.thresholds.rows:
    print(f"{row['method']:6s} stable up to k dt = {row['measured_kdt']:.4f} "
          f"(theory {row['theory_kdt']:.4f})")
assert abs(stability.thresholds.rows[0]["measured_kdt"] - 2.0) < 1e-6"""),
    new_code_cell("""k = 10.0
fig, ax = plt.subplots()
for kdt in (0.5, 1.5, 2.1):
    run = stepwise.solve("dahlquist", "euler", dt=kdt / k, until=12 * kdt / k, params={"k": k})
    ax.plot(run.t * k, run.y[:, 0], "o-", label=f"k dt = {kdt}: 1 - k dt = {1 - kdt:.2f}")
ax.set_xlabel("k t"); ax.set_ylabel("x"); ax.legend();"""),
]

CLOTH = [
    new_markdown_cell("# A cloth with explicit and implicit methods\n\nThe stiff cloth's springs "
                      "limit an explicit method's step; an implicit one takes steps far beyond "
                      "that limit, at the cost of a linear solve per step."),
    new_code_cell(SETUP + "\nimport os\nscene = os.path.join(str(stepwise._stepwise.scene_directory()), "
                  "\"cloth.toml\")"),
    new_code_cell("""runs = {}
for method, dt in [("rk4", 1e-3), ("symplectic-euler", 1e-3), ("backward-euler", 1e-2)]:
    runs[method] = stepwise.simulate(scene, method=method, dt=dt, until=0.5, frame_dt=0.01)
    sim = runs[method]
    print(f"{method:17s} dt = {dt:g}: {sim.status}, {sim.stats['steps']} steps, "
          f"{sim.stats['rhs_evals']} derivative evaluations, {sim.stats['wall_seconds']:.3f} s")"""),
    new_code_cell("""fig, ax = plt.subplots()
for sim in runs.values():
    stepwise.plot(sim, ax=ax)
ax.set_title("Energy drift of the cloth");"""),
    new_code_cell("""rk4 = runs["rk4"]
fig, ax = plt.subplots()
ax.plot(rk4.x[-1, :, 0], rk4.x[-1, :, 1], ".")
ax.set_aspect("equal"); ax.set_title(f"the cloth at t = {rk4.t[-1]:g} s (rk4)");"""),
    new_markdown_cell("The step limit of each method on the cloth, predicted from its stiffest "
                      "modes and measured:"),
    new_code_cell("""limits = stepwise.step_limit(scene, ["euler", "symplectic-euler", "rk4"], until=0.5)
for row in limits.step_limit.rows:
    print(f"{row['method']:17s} predicted {row['predicted_dt']:.3g} s, "
          f"measured {row['measured_dt']:.3g} s")"""),
]

OWN = [
    new_markdown_cell("# A method of your own, and a system of your own\n\nA method is a Butcher "
                      "table in a file; it takes part in every experiment like the built-in ones."),
    new_code_cell(SETUP + "\nimport pathlib, tempfile\nfolder = pathlib.Path(tempfile.mkdtemp())"),
    new_code_cell('''method = folder / "my_ralston.toml"
method.write_text("""name = "my-ralston"
order = 2
[runge_kutta]
A = [[0, 0], ["2/3", 0]]
b = ["1/4", "3/4"]
""")
result = stepwise.convergence("kepler", [str(method), "heun", "rk4"], until=2.0)
for row in result.orders.rows:
    print(row["method"], row["theory_order"], round(row["global_order"], 2))'''),
    new_markdown_cell("A right-hand side in Python: Lotka-Volterra, solved by three methods and "
                      "compared with the shipped ODE file of the same system."),
    new_code_cell("""a, b, c, d = 1.5, 1.0, 3.0, 1.0
def lotka_volterra(t, y):
    x, p = y
    return [a * x - b * x * p, -c * p + d * x * p]

def jacobian(t, y):
    x, p = y
    return [[a - b * p, -b * x], [d * p, -c + d * x]]

runs = {m: stepwise.solve(lotka_volterra, y0=[10.0, 5.0], t_span=(0, 15), method=m, jac=jacobian,
                          frame_dt=0.05, **step)
        for m, step in [("rk4", {"dt": 1e-3}), ("dopri5", {"rtol": 1e-8, "atol": 1e-10}),
                        ("cvode:bdf", {"rtol": 1e-8, "atol": 1e-10})]}
file_run = stepwise.solve("ode:lotka-volterra", "rk4", dt=1e-3, frame_dt=0.05)
for m, run in runs.items():
    print(f"{m:10s} {run.stats['rhs_evals']:6d} evaluations, differs from the ODE file's rk4 by "
          f"{np.max(np.abs(run.y - file_run.y)):.2e}")"""),
    new_code_cell("""fig, ax = plt.subplots()
for m, run in runs.items():
    ax.plot(run.y[:, 0], run.y[:, 1], label=m)
ax.set_xlabel("prey x"); ax.set_ylabel("predators y"); ax.legend();"""),
]


def write(name, cells):
    notebook = new_notebook(cells=cells, metadata={
        "kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"}})
    nbformat.write(notebook, os.path.join(HERE, name))


if __name__ == "__main__":
    write("orders_and_instability.ipynb", ORDERS)
    write("cloth_explicit_and_implicit.ipynb", CLOTH)
    write("your_own_method_and_system.ipynb", OWN)
