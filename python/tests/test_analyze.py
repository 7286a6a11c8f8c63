"""analyze() equals `tsm-tune analyze --json`, to the last digit."""
import pytest
import tsm_tune

from conftest import cli_json


@pytest.mark.parametrize("name", ["yu2005_fig4", "yu2005_fig4_1khz"])
def test_analyze_equals_the_cli(problems, name):
    spec = tsm_tune.Spec.load(f"problems/{name}.json")
    assert tsm_tune.analyze(spec) == cli_json("analyze", f"problems/{name}.json", "--json")


def test_analyze_without_the_entry_equals_the_cli_on_an_arm(problems):
    spec = tsm_tune.Spec.load("problems/puma560_track.json")
    ours = tsm_tune.analyze(spec, entry=False)
    assert ours == cli_json("analyze", "problems/puma560_track.json", "--no-entry", "--json")
    assert "entry" not in ours["certified"] and ours["certified"]["certified"]


def test_analyze_with_gains_equals_the_cli():
    gains_path = "reports/yu2005_tune/yu2005_fig4_tune.gains.json"
    spec = tsm_tune.Spec.load("problems/yu2005_fig4_tune.json")
    ours = tsm_tune.analyze(spec, gains=tsm_tune.Gains.load(gains_path))
    assert ours == cli_json("analyze", "problems/yu2005_fig4_tune.json", "--gains", gains_path,
                            "--json")
    assert ours != tsm_tune.analyze(spec)  # the gains were applied


def test_analyze_rejects_what_is_not_gains():
    spec = tsm_tune.Spec.load("problems/yu2005_fig4.json")
    with pytest.raises(tsm_tune.InputError, match="gains"):
        tsm_tune.analyze(spec, gains={"k1": [1, 2]})
