"""`import stepwise`: every function of the module, its results equal to the
command line's for the same arguments, a Python right-hand side against its
exact solution, errors as Python exceptions, Ctrl-C, the GIL released."""

import csv
import math
import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import stepwise


def read_csv(path):
    with open(path, encoding="utf-8") as f:
        return list(csv.DictReader(f))


def test_lists_hold_the_command_lines_fields():
    methods = {m["name"]: m for m in stepwise.methods()}
    assert {"euler", "rk4", "cvode:bdf", "gsl:rk8pd", "backward-euler"} <= set(methods)
    assert methods["rk4"]["order"] == 4 and methods["rk4"]["kind"] == "explicit"
    assert methods["cvode:bdf"]["order"] is None and methods["cvode:bdf"]["step"] == "adaptive"
    assert methods["backward-euler"]["needs"] == "Jacobian"
    listed = subprocess.run([os.environ["STEPWISE_BINARY"], "methods"], capture_output=True,
                            text=True, check=True).stdout
    assert all(name in listed for name in methods)
    problems = {p["name"]: p for p in stepwise.problems()}
    assert problems["kepler"]["solution"] == "exact" and problems["kepler"]["n"] == 4
    assert problems["ode:lotka-volterra"]["parameters"] == {"a": 1.5, "b": 1.0, "c": 3.0, "d": 1.0}
    assert problems["ode:pendulum"]["components"] == ["theta", "omega"]


def test_solve_equals_the_command_line_to_the_last_digit(cli):
    run = stepwise.solve("kepler", "rk4", dt=1e-3, frame_dt=0.25)
    out = cli("solve", "--problem", "kepler", "--method", "rk4", "--dt", "1e-3", "--frame-dt",
              "0.25")
    rows = read_csv(out / "trajectory.csv")
    assert run.y.shape == (len(rows), 4) and run.components == ["y0", "y1", "y2", "y3"]
    assert np.array_equal(run.t, [float(r["t"]) for r in rows])
    assert np.array_equal(run.y, [[float(r[c]) for c in run.components] for r in rows])
    # T / dt = 6283.2: 6283 whole steps and a shorter last one
    assert run.status == "ok" and run.stats["steps"] == math.ceil(run.T / 1e-3)
    assert run.max_error < 1e-9 and run.reference_source == "exact solution"


def test_an_ode_file_solves_with_its_parameters_and_invariants():
    run = stepwise.solve("ode:pendulum", "euler", dt=0.01, params={"theta0": 0.5})
    assert run.y[0, 0] == 0.5
    assert run.invariants["energy"]["largest_drift"] > 0.01
    assert any("energy drifted" in w for w in run.warnings)


@pytest.mark.parametrize("method, step, bound", [
    ("rk4", {"dt": 1e-2}, 1e-8),
    ("dopri5", {"rtol": 1e-9, "atol": 1e-12}, 1e-7),
    ("cvode:bdf", {"rtol": 1e-9, "atol": 1e-12}, 1e-6),
])
def test_a_python_right_hand_side_against_its_exact_solution(method, step, bound):
    # y' = -2 t y, y(0) = 1: y = exp(-t^2)
    run = stepwise.solve(lambda t, y: -2.0 * t * y, y0=[1.0], t_span=(0.0, 2.0), method=method,
                         jac=lambda t, y: [[-2.0 * t]], **step)
    assert run.status == "ok"
    assert abs(run.y[-1, 0] - math.exp(-4.0)) < bound
    exact = np.exp(-run.t ** 2)
    assert np.max(np.abs(run.y[:, 0] - exact)) < bound


def test_an_implicit_method_on_a_python_system_without_jac_uses_differences_of_order_one():
    # Backward Euler with the forward-difference Jacobian: the error halves with dt
    errors = []
    for dt in (1e-2, 5e-3):
        run = stepwise.solve(lambda t, y: np.array([y[1], -y[0]]), y0=[1.0, 0.0],
                             t_span=(0.0, 1.0), method="backward-euler", dt=dt)
        assert run.jacobian == "forward differences"
        errors.append(abs(run.y[-1, 0] - math.cos(1.0)))
    assert math.log2(errors[0] / errors[1]) == pytest.approx(1.0, abs=0.05)


def test_simulate_equals_the_command_line(cli, scenes):
    scene = os.path.join(scenes, "spring.toml")
    sim = stepwise.simulate(scene, method="rk4", dt=1e-3, until=0.5, output_every=10)
    out = cli("simulate", scene, "--method", "rk4", "--dt", "1e-3", "--until", "0.5",
              "--output-every", "10", "--quiet")
    energy = read_csv(out / "energy.csv")
    assert sim.status == "ok" and sim.x.shape == (len(energy), 2, 2)
    assert np.array_equal(sim.t, [float(r["t"]) for r in energy])
    assert np.array_equal(sim.energy["total"], [float(r["total"]) for r in energy])
    trajectory = read_csv(out / "trajectory.csv")
    last = [r for r in trajectory if float(r["t"]) == sim.t[-1]]
    assert np.array_equal(sim.x[-1], [[float(r["x"]), float(r["y"])] for r in last])
    assert "springs" in sim.effects


def test_simulate_takes_toml_text_and_reports_a_divergence(scenes):
    with open(os.path.join(scenes, "stiff_chain.toml"), encoding="utf-8") as f:
        text = f.read()
    sim = stepwise.simulate(text, method="euler", dt=1e-3, until=0.2)
    assert sim.status == "diverged" and "diverged at t =" in sim.message
    assert np.all(np.isfinite(sim.x))


@pytest.mark.parametrize("experiment, arguments, tables", [
    ("convergence", ["--problem", "dahlquist", "--method", "euler,heun,rk4"],
     ["convergence", "orders"]),
    ("stability", ["--method", "euler,rk4"], ["stability", "thresholds", "trajectories"]),
    ("stability", ["--problem", "ode:two-rates", "--method", "euler,rk4"],
     ["problem_thresholds", "eigenvalues"]),
])
def test_experiments_write_the_command_lines_tables(cli, experiment, arguments, tables):
    if experiment == "convergence":
        result = stepwise.convergence("dahlquist", "euler,heun,rk4")
    elif "--problem" in arguments:
        result = stepwise.stability(["euler", "rk4"], problem="ode:two-rates")
    else:
        result = stepwise.stability(["euler", "rk4"])
    out = cli(experiment, *arguments)
    for name in tables:
        with open(out / f"{name}.csv", encoding="utf-8") as f:
            assert getattr(result, name).text == f.read(), name


def test_work_precision_and_step_limit_rows(cli, scenes):
    wp = stepwise.work_precision("oscillator", ["rk4", "dopri5"], points=4, tol_max=1e-4,
                                 tol_min=1e-8, min_seconds=0.01)
    out = cli("work-precision", "--problem", "oscillator", "--method", "rk4,dopri5", "--points",
              "4", "--tol-max", "1e-4", "--tol-min", "1e-8", "--min-seconds", "0.01")
    rows = read_csv(out / "work_precision.csv")
    table = wp.work_precision
    assert len(table) == len(rows)
    # the same runs: the same errors and evaluations (wall times differ)
    assert np.array_equal(table["error"], [float(r["error"]) for r in rows])
    assert np.array_equal(table["rhs_evals"], [float(r["rhs_evals"]) for r in rows])
    scene = os.path.join(scenes, "stiff_chain.toml")
    limit = stepwise.step_limit(scene, ["euler", "rk4"], until=0.05)
    out = cli("step-limit", scene, "--method", "euler,rk4", "--until", "0.05")
    with open(out / "step_limit.csv", encoding="utf-8") as f:
        assert limit.step_limit.text == f.read()


def test_bad_input_is_a_value_error_with_the_command_lines_message(tmp_path):
    with pytest.raises(ValueError, match=r"unknown method 'rk5' \(did you mean 'rk4'\?\)"):
        stepwise.solve("kepler", "rk5", dt=0.1)
    with pytest.raises(ValueError, match="takes a fixed step: give dt"):
        stepwise.solve("kepler", "rk4")
    ode = tmp_path / "typo.toml"
    ode.write_text('name = "typo"\nvariables = ["x"]\nuntil = 1\n[initial]\nx = 1\n'
                   '[equations]\nx = "-k*x"\n')
    with pytest.raises(ValueError, match=r"typo.toml:7:7: \[equations\] x, column 2 of "
                                         r"\"-k\*x\": unknown name 'k'"):
        stepwise.solve(str(ode), "rk4", dt=0.1)
    with pytest.raises(ValueError, match="f\\(t, y\\) returned 2 numbers, not 1"):
        stepwise.solve(lambda t, y: [1.0, 2.0], y0=[1.0], t_span=(0, 1), method="euler", dt=0.1)


def test_a_solver_failure_is_a_runtime_error_and_a_python_error_passes_through():
    with pytest.raises(RuntimeError, match="CV_TOO_MUCH_WORK"):
        stepwise.solve("robertson", "cvode:bdf", rtol=1e-6, atol=1e-10, max_steps=5)

    def broken(t, y):
        raise ZeroDivisionError("the student's bug")
    with pytest.raises(ZeroDivisionError, match="the student's bug"):
        stepwise.solve(broken, y0=[1.0], t_span=(0, 1), method="cvode:adams", rtol=1e-6)


def interrupt_after(seconds):
    timer = threading.Timer(seconds, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    return timer


def test_ctrl_c_stops_a_long_run_with_keyboard_interrupt():
    for long_run in (lambda: stepwise.solve("kepler", "rk4", dt=1e-7),
                     lambda: stepwise.convergence("kepler", ["rk4"], dt_min=1e-7, points=3),
                     lambda: stepwise.solve(lambda t, y: -y, y0=[1.0], t_span=(0, 5e4),
                                            method="euler", dt=1e-3)):
        interrupt_after(0.5)
        started = time.monotonic()
        with pytest.raises(KeyboardInterrupt):
            long_run()
        assert time.monotonic() - started < 10
    # and the next run is not cancelled
    assert stepwise.solve("dahlquist", "rk4", dt=0.01).status == "ok"


def test_the_gil_is_released_while_cpp_runs():
    counted = []
    done = threading.Event()

    def count():
        while not done.is_set():
            counted.append(1)
            time.sleep(0.001)
    counter = threading.Thread(target=count)
    counter.start()
    started = time.monotonic()
    stepwise.solve("kepler", "rk4", dt=2e-6)
    elapsed = time.monotonic() - started
    done.set()
    counter.join()
    # the counter ran through the solve: about one count a millisecond
    assert elapsed > 0.2 and len(counted) > 0.3 * elapsed * 1000


def test_tables_and_runs_give_dataframes_where_pandas_is():
    result = stepwise.convergence("dahlquist", ["euler"], points=4)
    try:
        import pandas  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError, match="apt-get install python3-pandas"):
            result.orders.frame()
        return
    frame = result.orders.frame()
    assert list(frame["method"]) == ["euler"]
    run = stepwise.solve("ode:lotka-volterra", "rk4", dt=0.1)
    assert list(run.frame().columns) == ["t", "x", "y"]


def test_progress_is_shown_when_asked(capsys):
    stepwise.solve("kepler", "rk4", dt=1e-4, progress=True)
    assert "solve: 100 %" in capsys.readouterr().out
    seen = []
    stepwise.solve("kepler", "rk4", dt=1e-4, progress=seen.append)
    assert seen and seen[-1] == pytest.approx(1.0)


def test_plot_draws_the_figures_of_stepwise_plot_and_onto_an_axes(scenes):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    run = stepwise.solve("ode:lotka-volterra", "rk4", dt=0.01, frame_dt=0.1)
    figures = stepwise.plot(run)
    assert len(figures) == 2  # the solution, and the phase portrait of two components
    assert figures[1].axes[0].get_xlabel() == "x" and figures[1].axes[0].get_ylabel() == "y"
    orders = stepwise.plot(stepwise.convergence("dahlquist", ["euler", "rk4"]))
    assert orders and all(f.axes for f in orders)
    fig, ax = plt.subplots()
    sim = stepwise.simulate(os.path.join(scenes, "spring.toml"), dt=1e-3, until=0.2)
    assert stepwise.plot(sim, ax=ax) is ax and len(ax.get_lines()) == 1
    # the experiments onto a lecturer's own Axes: one line per method
    for result, methods in ((stepwise.convergence("dahlquist", ["euler", "rk4"]), 2),
                            (stepwise.stability(["euler", "heun", "rk4"]), 3)):
        fig, ax = plt.subplots()
        assert stepwise.plot(result, ax=ax, title="mine") is ax
        assert len([l for l in ax.get_lines() if not l.get_label().startswith("_")]) == methods
        assert ax.get_title() == "mine"
    fig, ax = plt.subplots()
    stepwise.plot(stepwise.stability(["euler", "rk4"], problem="ode:two-rates"), ax=ax)
    assert len(ax.patches) == 4  # theory and measured bars of two methods
    plt.close("all")
