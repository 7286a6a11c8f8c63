"""analyze() equals `tsm-tune analyze --json`, to the last digit."""
import pytest
import tsm_tune

from conftest import cli_json


def test_analyze_equals_the_cli(problems):
    spec = tsm_tune.Spec.load("problems/yu2005_fig4.json")
    assert tsm_tune.analyze(spec) == cli_json("analyze", "problems/yu2005_fig4.json", "--json")


# The entry time costs seconds: compared once, on the paper's task at 1 kHz;
# the arm without it.
@pytest.mark.parametrize("name,entry", [("yu2005_fig4_1khz", True), ("puma560_track", False)])
def test_a_sampled_spec_equals_the_cli(problems, name, entry):
    spec = tsm_tune.Spec.load(f"problems/{name}.json")
    ours = tsm_tune.analyze(spec, entry=entry)
    flags = [] if entry else ["--no-entry"]
    assert ours == cli_json("analyze", f"problems/{name}.json", *flags, "--json")
    assert ("entry" in ours["certified"]) == entry and ours["certified"]["certified"]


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
