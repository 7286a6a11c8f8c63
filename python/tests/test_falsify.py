"""falsify(): the CLI's worst case and record, its replay by simulate(scenario=...), bad input."""
import json

import pytest
import tsm_tune

from conftest import ROOT, run_cli

SPEC = ROOT / "problems" / "yu2005_fig4_1khz.json"


@pytest.fixture(scope="module")
def found():
    return tsm_tune.falsify(tsm_tune.Spec.load(str(SPEC)), budget=30, seed=2, threads=2)


def test_equals_the_cli_on_the_same_seed(tmp_path, found):
    run_cli("falsify", SPEC, "--budget", 30, "--seed", 2, "-o", tmp_path, expect=5)
    assert found.summary == json.loads((tmp_path / "falsify.json").read_text())
    assert found.worst == json.loads((tmp_path / "worst.json").read_text())
    assert found.margin == found.worst["margin"]["value"] < 0
    assert len(found.history) == 30 and found.history[-1] == found.margin


def test_the_worst_case_replays_exactly(found):
    spec = tsm_tune.Spec.load(str(SPEC))
    run = tsm_tune.simulate(spec, scenario=found.worst)
    assert run.metrics["joints"] == found.summary["worst_metrics"]


def test_bad_input_names_the_argument():
    spec = tsm_tune.Spec.load(str(SPEC))
    with pytest.raises(tsm_tune.InputError, match="family"):
        tsm_tune.falsify(spec, family="square")
    with pytest.raises(tsm_tune.SpecError, match="link_factors"):
        tsm_tune.simulate(spec, scenario={"scenario": {"link_factors": [1], "q0_offset": [0, 0],
                                                       "qdot0_offset": [0, 0]}})
