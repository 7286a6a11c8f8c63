"""robust(): the CLI's summary, the records as a structured array, Ctrl-C and resume."""
import json
import os
import signal
import threading

import numpy as np
import pytest
import tsm_tune

from conftest import ROOT, run_cli, write_spec


# Samples of the studies compared here: enough that every variant's percentiles
# and a Ctrl-C mid-run are exercised, few enough for the sanitized build.
N = 400


@pytest.fixture(scope="module")
def spec_path(tmp_path_factory):
    # The robustness study of the paper's task on its 1 kHz variant over 4 s
    # (the committed study also runs the continuous law, 30x slower per sample).
    d = json.loads((ROOT / "problems" / "yu2005_fig4_robust.json").read_text())
    d["robustness"]["implementations"] = [1000]
    d["simulation"]["horizon"] = 4.0
    d["name"] = "robust_1khz"
    return write_spec(tmp_path_factory.mktemp("robust"), d, "robust_1khz")


@pytest.fixture(scope="module")
def study(spec_path):
    return tsm_tune.robust(tsm_tune.Spec.load(str(spec_path)), samples=N, threads=2)


def test_a_study_equals_the_cli_summary(tmp_path, spec_path, study):
    run_cli("robust", spec_path, "--samples", N, "-o", tmp_path / "cli")
    assert study.summary == json.loads((tmp_path / "cli" / "summary.json").read_text())
    assert study.summary["samples"] == N and study.output is None


def test_records_are_a_structured_array(study):
    r = study.records
    assert r.shape == (N * len(study.variants),)
    assert r.dtype["index"] == np.uint64 and r.dtype["status"].kind == "U"
    assert r.dtype["final_abs_q_error"].shape == (2,)
    assert r.dtype["final_abs_q_error"].base == np.float64
    np.testing.assert_array_equal(np.unique(r["index"]), np.arange(N))
    assert len(study.samples) == N and "link_factors" in study.samples[0]


def test_records_give_the_summary_percentiles(study):
    # Type-7 quantiles are NumPy's default: an independent check of the summary.
    variant = study.summary["variants"][0]
    rows = study.records[study.records["variant"] == 0]
    for j in range(2):
        ours = np.percentile(rows["chattering_index"][:, j], [5, 50, 95, 99, 100])
        entry = variant["percentiles"]["chattering_index"][j]
        theirs = [entry[k] for k in ("p5", "p50", "p95", "p99", "max")]
        np.testing.assert_allclose(ours, theirs, rtol=1e-12)


def test_an_output_folder_holds_the_cli_report(tmp_path, spec_path, study):
    out = tmp_path / "py"
    ours = tsm_tune.robust(tsm_tune.Spec.load(str(spec_path)), samples=N, output=str(out))
    assert ours.output == str(out)
    assert json.loads((out / "summary.json").read_text()) == study.summary
    assert (out / "report.html").exists() and (out / "samples.jsonl").exists()


def test_ctrl_c_stops_and_a_rerun_resumes_to_the_same_summary(tmp_path, spec_path, study):
    spec = tsm_tune.Spec.load(str(spec_path))
    out = tmp_path / "resumed"
    calls = []

    def interrupt_once(done, total, unit):
        calls.append(done)
        if len(calls) == 1:
            os.kill(os.getpid(), signal.SIGINT)

    with pytest.raises(KeyboardInterrupt):
        tsm_tune.robust(spec, samples=N, output=str(out), progress=interrupt_once)
    lines = (out / "samples.jsonl").read_text().splitlines()
    assert 1 < len(lines) < N + 1  # the header and some, not all, samples
    assert not (out / "summary.json").exists()
    resumed = tsm_tune.robust(spec, samples=N, output=str(out))
    assert resumed.summary == study.summary


def test_an_edited_record_is_reported_and_run_again(tmp_path, spec_path):
    spec = tsm_tune.Spec.load(str(spec_path))
    out = tmp_path / "edited"
    first = tsm_tune.robust(spec, samples=20, output=str(out))
    assert first.rejected == []
    path = out / "samples.jsonl"
    lines = path.read_text().splitlines(keepends=True)
    assert '"status":"ok"' in lines[5]  # line 6: a record, whose checksum no longer matches
    lines[5] = lines[5].replace('"status":"ok"', '"status":"diverged"', 1)
    path.write_text("".join(lines))
    again = tsm_tune.robust(spec, samples=20, output=str(out))
    assert len(again.rejected) == 1
    assert "line 6" in again.rejected[0]["message"]
    assert again.rejected[0]["index"] == json.loads(lines[5])["index"]
    assert again.summary == first.summary


def test_bad_arguments_raise_input_error(spec_path):
    spec = tsm_tune.Spec.load(str(spec_path))
    with pytest.raises(tsm_tune.InputError, match="samples"):
        tsm_tune.robust(spec, samples=0)
    with pytest.raises(tsm_tune.InputError, match="engines"):
        tsm_tune.robust(spec, samples=1, engines=["bullet"])
    with pytest.raises(tsm_tune.InputError, match="compare"):
        tsm_tune.robust(spec, samples=1, compare=[None])
    with pytest.raises(tsm_tune.OutputError):
        tsm_tune.robust(spec, samples=1, output="/proc/no-such-folder/x")
