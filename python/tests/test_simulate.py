"""simulate(): metrics equal `simulate --json`; the arrays are the CSV's columns."""
import threading
import time

import numpy as np
import pytest
import tsm_tune

from conftest import cli_json, run_cli

ARRAYS = ["q", "qdot", "q_d", "qdot_d", "q_error", "qdot_error", "s", "tau_cmd", "tau",
          "disturbance"]
CSV_COLUMNS = {"q": "q", "qdot": "qdot", "q_d": "qd", "qdot_d": "qdotd", "q_error": "e",
               "qdot_error": "edot", "s": "s", "tau_cmd": "tau_cmd", "tau": "tau",
               "disturbance": "d"}


@pytest.fixture(scope="module")
def fig4():
    spec = tsm_tune.Spec.load("problems/yu2005_fig4.json")
    return spec, tsm_tune.simulate(spec)


def test_metrics_equal_the_cli(fig4):
    _, result = fig4
    assert result.metrics == cli_json("simulate", "problems/yu2005_fig4.json", "--json")
    assert result.law == "continuous_tsm"


def test_arrays_have_the_documented_shapes_and_dtypes(fig4):
    spec, result = fig4
    n = result.t.shape[0]
    assert result.t.dtype == np.float64 and result.t.ndim == 1
    assert n == round(result.metrics["t_end"] / 0.001) + 1  # record_interval 1 ms, both ends
    for name in ARRAYS:
        a = getattr(result, name)
        assert a.shape == (n, spec.dof) and a.dtype == np.float64, name
        assert a.flags["C_CONTIGUOUS"] and not a.flags["OWNDATA"], name  # a view, no copy
        assert not a.flags["WRITEABLE"], name
    np.testing.assert_array_equal(result.q_error, result.q - result.q_d)


def test_arrays_equal_the_cli_csv(tmp_path, fig4):
    spec, result = fig4
    csv = tmp_path / "fig4.csv"
    run_cli("simulate", "problems/yu2005_fig4.json", "--csv", csv)
    table = np.genfromtxt(csv, delimiter=",", names=True)
    np.testing.assert_allclose(result.t, table["t"], rtol=1e-8, atol=0)
    for name, column in CSV_COLUMNS.items():
        for j in range(spec.dof):
            # The CSV holds 10 significant digits.
            np.testing.assert_allclose(getattr(result, name)[:, j], table[f"{column}_{j + 1}"],
                                       rtol=1e-9, atol=1e-300, err_msg=name)


def test_law_and_gains_overrides_equal_the_cli():
    spec = tsm_tune.Spec.load("problems/yu2005_double_power.json")
    ours = tsm_tune.simulate(spec, law="continuous_tsm").metrics
    assert ours["law"] == "continuous_tsm"
    assert ours == cli_json("simulate", "problems/yu2005_double_power.json", "--law",
                            "continuous_tsm", "--json")
    spec = tsm_tune.Spec.load("problems/yu2005_fig4.json")
    gains_path = "reports/yu2005_tune/yu2005_fig4_tune.gains.json"
    ours = tsm_tune.simulate(spec, gains=tsm_tune.Gains.load(gains_path)).metrics
    assert ours == cli_json("simulate", "problems/yu2005_fig4.json", "--gains", gains_path,
                            "--json")


def test_a_sampled_spec_with_the_mujoco_engine_equals_the_cli():
    spec = tsm_tune.Spec.load("problems/puma560_track.json")
    ours = tsm_tune.simulate(spec, engine="mujoco", check_convergence=True).metrics
    theirs = cli_json("simulate", "problems/puma560_track.json", "--engine", "mujoco",
                      "--check-convergence", "--json")
    assert ours == theirs and "convergence" in ours


def test_bad_overrides_raise_input_error():
    spec = tsm_tune.Spec.load("problems/yu2005_fig4.json")
    with pytest.raises(tsm_tune.InputError, match="law"):
        tsm_tune.simulate(spec, law="sliding_bananas")
    with pytest.raises(tsm_tune.InputError):
        tsm_tune.simulate(spec, engine="bullet")


def test_the_gil_is_released_while_it_runs():
    spec = tsm_tune.Spec.load("problems/yu2005_fig4.json")
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.002)

    worker = threading.Thread(target=count)
    start = time.monotonic()
    worker.start()
    tsm_tune.simulate(spec)
    end = time.monotonic()
    stop.set()
    worker.join()
    during = [t for t in ticks if start < t < end]
    assert end - start > 0.05 and len(during) >= 5
