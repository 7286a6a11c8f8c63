"""analyze() equals `tsm-tune analyze --json`, to the last digit."""
import json

import pytest
import tsm_tune

from conftest import cli_json, write_spec


def test_analyze_equals_the_cli(problems):
    spec = tsm_tune.Spec.load("problems/yu2005_fig4.json")
    assert tsm_tune.analyze(spec) == cli_json("analyze", "problems/yu2005_fig4.json", "--json")


# The entry time costs seconds: on the paper's task at 1 kHz with a 0.5 s
# horizon it is followed for 0.5 s and not reached (its key is there all the
# same); the arm without it.
@pytest.mark.parametrize("name,entry", [("yu2005_fig4_1khz", True), ("puma560_track", False)])
def test_a_sampled_spec_equals_the_cli(problems, tmp_path, name, entry):
    path = problems / f"{name}.json"
    if entry:
        spec_dict = json.loads(path.read_text())
        spec_dict["simulation"]["horizon"] = 0.5
        path = write_spec(tmp_path, spec_dict, name)
    ours = tsm_tune.analyze(tsm_tune.Spec.load(str(path)), entry=entry)
    flags = [] if entry else ["--no-entry"]
    assert ours == cli_json("analyze", path, *flags, "--json")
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
