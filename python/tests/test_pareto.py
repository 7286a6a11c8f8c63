"""pareto(), pick() and merge(): the CLI's front, picked gains file and merged report."""
import json

import pytest
import tsm_tune

from conftest import ROOT, run_cli, write_spec


@pytest.fixture(scope="module")
def front_spec(tmp_path_factory):
    # The paper's Pareto task with a small budget (the front only has to exist
    # and match the CLI's, which runs the same search).
    d = json.loads((ROOT / "problems" / "yu2005_fig4_pareto.json").read_text())
    d["tuning"]["pareto"] = {"population": 8, "generations": 2}
    d["simulation"]["horizon"] = 3.5
    d["name"] = "small_front"
    return write_spec(tmp_path_factory.mktemp("pareto"), d, "small_front")


@pytest.fixture(scope="module")
def cli_front(front_spec, tmp_path_factory):
    out = tmp_path_factory.mktemp("cli") / "front"
    run_cli(front_spec, "--pareto", "--seed", 3, "-o", out)
    return out


def test_pareto_equals_the_cli_front(front_spec, cli_front, tmp_path):
    out = tmp_path / "py_front"
    front = tsm_tune.pareto(tsm_tune.Spec.load(str(front_spec)), seed=3, threads=1,
                            output=str(out))
    assert front == json.loads((cli_front / "front.json").read_text())
    assert (out / "front.json").read_text() == (cli_front / "front.json").read_text()
    assert (out / "front.html").exists()


def test_pick_equals_the_cli_pick(cli_front, tmp_path):
    run_cli("pick", cli_front, "--knee", "-o", tmp_path / "cli.gains.json")
    gains = tsm_tune.pick(str(cli_front), knee=True, output=str(tmp_path / "py.gains.json"))
    cli = json.loads((tmp_path / "cli.gains.json").read_text())
    assert gains.to_dict() == cli
    assert json.loads((tmp_path / "py.gains.json").read_text()) == cli
    first = cli["objectives"]
    name = next(iter(json.loads((cli_front / "front.json").read_text())["objectives"]))
    # Within a limit at the knee's own value, the best in the first objective is no worse.
    within = tsm_tune.pick(str(cli_front), max={name: first[name]})
    assert within.to_dict()["objectives"][name] <= first[name]


def test_pick_refuses_bad_choices(cli_front):
    with pytest.raises(tsm_tune.InputError, match="exactly one"):
        tsm_tune.pick(str(cli_front), knee=True, index=0)
    with pytest.raises(tsm_tune.InputError, match="--index"):
        tsm_tune.pick(str(cli_front), index=999)
    with pytest.raises(tsm_tune.InputError, match="not an objective"):
        tsm_tune.pick(str(cli_front), max={"torque": 1.0})
    with pytest.raises(tsm_tune.InputError, match="front.json"):
        tsm_tune.pick(str(cli_front / "missing"), knee=True)


def test_pareto_needs_objectives(problems):
    with pytest.raises(tsm_tune.SpecError, match="objectives"):
        tsm_tune.pareto(tsm_tune.Spec.load(str(problems / "yu2005_fig4_tune.json")))


def test_merge_equals_the_cli_merge(tmp_path):
    d = json.loads((ROOT / "problems" / "yu2005_fig4_robust.json").read_text())
    d["robustness"]["implementations"] = [1000]
    d["simulation"]["horizon"] = 2.0
    d["name"] = "merge_1khz"
    spec = write_spec(tmp_path, d, "merge_1khz")
    shards = [tmp_path / "s1", tmp_path / "s2"]
    for k, out in enumerate(shards, 1):
        run_cli("robust", spec, "--samples", 12, "--shard", f"{k}/2", "-o", out)
    run_cli("merge", *shards, "-o", tmp_path / "cli", "--spec", spec, "--samples", 12)
    study = tsm_tune.merge([str(s) for s in shards], str(tmp_path / "py"),
                           tsm_tune.Spec.load(str(spec)), samples=12, threads=1)
    cli = json.loads((tmp_path / "cli" / "summary.json").read_text())
    assert study.summary == cli
    assert (tmp_path / "py" / "summary.json").read_text() == (tmp_path / "cli" / "summary.json").read_text()
    assert len(study.records) == 12
    with pytest.raises(tsm_tune.SpecError):
        tsm_tune.merge([str(shards[0])], str(tmp_path / "half"), tsm_tune.Spec.load(str(spec)),
                       samples=12)
