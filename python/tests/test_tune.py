"""tune(): the CLI's gains file, its failures as exceptions, progress and Ctrl-C."""
import json
import os
import signal
import threading
import time

import pytest
import tsm_tune

from conftest import ROOT, run_cli, write_spec

# A short search of the paper's design task (the committed spec runs 3 starts
# of 1000 + 260 evaluations); every step of the tuner still runs. Over 3.5 s
# instead of 6 s, like the C++ tuner tests: both bands are asked from 3 s on,
# which is still checked, and what these tests compare does not depend on it.
QUICK = {"global_evaluations": 40, "starts": 1, "local_evaluations": 10}
HORIZON = 3.5


def quick_spec(tmp_path, base="yu2005_fig4_tune.json", **specs):
    d = json.loads((ROOT / "problems" / base).read_text())
    d["tuning"].update(QUICK)
    d["simulation"]["horizon"] = HORIZON
    d["specs"].update(specs)
    d["name"] = "quick_tune"
    return write_spec(tmp_path, d, "quick_tune")


@pytest.fixture(scope="module")
def tuned(tmp_path_factory):
    """The quick task tuned once for this module (seed 2, one thread), with the progress
    callback's calls: (spec path, gains, calls, folder). Its 1 kHz variant: a sampled run
    costs a fifth of a continuous one, and the tuner's path is the same."""
    folder = tmp_path_factory.mktemp("tuned")
    path = quick_spec(folder, "yu2005_fig4_tune_1khz.json")
    calls = []
    gains = tsm_tune.tune(tsm_tune.Spec.load(str(path)), seed=2, threads=1,
                          progress=lambda done, total, unit: calls.append(
                              (done, total, unit, threading.get_ident())))
    return path, gains, calls, folder


def test_tune_equals_the_cli_gains_file(tuned):
    path, gains, calls, folder = tuned
    out = folder / "cli.gains.json"
    run_cli(path, "--seed", 2, "-o", out)  # all cores: the file does not depend on threads
    assert gains.to_dict() == json.loads(out.read_text())
    assert gains.to_dict()["seed"] == 2
    saved = folder / "py.gains.json"
    gains.save(str(saved))
    assert saved.read_bytes() == out.read_bytes()
    # The callback ran on this thread only, for both phases, within its totals.
    assert {c[3] for c in calls} == {threading.get_ident()}
    assert {c[2] for c in calls} <= {"candidates", "rates"} and calls
    assert all(0 <= c[0] <= c[1] for c in calls)


def test_tuned_gains_feed_simulate_and_analyze(tuned):
    path, gains, _, _ = tuned
    spec = tsm_tune.Spec.load(str(path))
    assert gains.source == "quick_tune.gains.json"
    metrics = tsm_tune.simulate(spec, gains=gains).metrics
    assert metrics["status"] == "ok"
    analysis = tsm_tune.analyze(spec, gains=gains, entry=False)
    assert analysis["resolved_spec"]["controller"]["k1"] == list(gains.values["k1"])


def test_an_analytically_infeasible_task_raises_infeasible_error():
    spec = tsm_tune.Spec.load("problems/yu2005_fig4_infeasible.json")
    with pytest.raises(tsm_tune.InfeasibleError, match="eq. \\(42\\)"):
        tsm_tune.tune(spec)
    run_cli("problems/yu2005_fig4_infeasible.json", "-o", "/dev/null", expect=3)


def test_a_spec_below_the_simulation_resolution_raises_infeasible_error(tmp_path):
    path = quick_spec(tmp_path, q_error=[1e-15, 0.001])  # ε × 3 rad × √N is ~2e-13
    with pytest.raises(tsm_tune.InfeasibleError, match="specs.q_error\\[0\\] = 1e-15 rad"):
        tsm_tune.tune(tsm_tune.Spec.load(str(path)))
    out = run_cli(path, "-o", tmp_path / "none.gains.json", expect=3).stdout
    assert "tighter than the simulation can resolve" in out
    assert not (tmp_path / "none.gains.json").exists()


def test_a_search_without_feasible_gains_raises_not_found_error(tmp_path):
    path = quick_spec(tmp_path, peak_torque_limit=[50, 50])  # the task needs ~350 N m
    with pytest.raises(tsm_tune.NotFoundError, match="peak_torque"):
        tsm_tune.tune(tsm_tune.Spec.load(str(path)))
    run_cli(path, "-o", tmp_path / "none.gains.json", expect=4)
    assert not (tmp_path / "none.gains.json").exists()


def test_bad_arguments_raise_input_error(tmp_path):
    spec = tsm_tune.Spec.load(str(quick_spec(tmp_path)))
    with pytest.raises(tsm_tune.InputError, match="threads"):
        tsm_tune.tune(spec, threads=-1)
    with pytest.raises(tsm_tune.SpecError, match="pareto\\(spec\\)"):
        tsm_tune.tune(tsm_tune.Spec.load("problems/yu2005_fig4_pareto.json"))


def test_ctrl_c_stops_the_search_cleanly():
    spec = tsm_tune.Spec.load("problems/yu2005_fig4_tune.json")  # about a minute in full
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        tsm_tune.tune(spec)
    assert time.monotonic() - start < 10


def test_an_exception_in_the_progress_callback_stops_the_search():
    spec = tsm_tune.Spec.load("problems/yu2005_fig4_tune.json")

    def fail(done, total, unit):
        raise RuntimeError("stop here")

    start = time.monotonic()
    with pytest.raises(RuntimeError, match="stop here"):
        tsm_tune.tune(spec, progress=fail)
    assert time.monotonic() - start < 10
