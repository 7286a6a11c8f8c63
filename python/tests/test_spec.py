"""Spec and Gains: the CLI's validation and messages, the resolved spec, gains files."""
import json

import numpy as np
import pytest
import tsm_tune

from conftest import ROOT, cli_json, run_cli


def test_load_resolves_the_spec_as_the_cli_does(problems):
    spec = tsm_tune.Spec.load(str(problems / "yu2005_fig4.json"))
    assert spec.name == "yu2005_fig4" and spec.dof == 2 and spec.law == "continuous_tsm"
    resolved = cli_json("analyze", "problems/yu2005_fig4.json", "--json")["resolved_spec"]
    assert spec.to_dict() == resolved


def test_warnings_are_the_clis(problems):
    # robots/puma560.urdf: link 1 (mass 0, an inertia) and link 3 (principal
    # inertias failing A + B >= C) as the toolbox publishes them.
    spec = tsm_tune.Spec.load(str(problems / "puma560_track.json"))
    printed = run_cli("analyze", problems / "puma560_track.json", "--no-entry").stderr
    assert len(spec.warnings) == 2
    assert printed == "".join("tsm-tune: warning: " + w + "\n" for w in spec.warnings)
    assert tsm_tune.Spec.load(str(problems / "yu2005_fig4.json")).warnings == []


def test_from_dict_equals_load(problems):
    path = problems / "panda_track.json"
    from_file = tsm_tune.Spec.load(str(path))
    from_dict = tsm_tune.Spec.from_dict(json.loads(path.read_text()), file=str(path))
    assert from_dict.to_dict() == from_file.to_dict()
    assert from_dict.dof == 7


@pytest.mark.parametrize(
    "change, json_path",
    [
        (lambda d: d["controller"].__setitem__("gamma", [2.5, 1.48]), "/controller/gamma/0"),
        (lambda d: d["specs"].__setitem__("q_error", "small"), "/specs/q_error"),
        (lambda d: d.__setitem__("plantt", {}), "/plantt"),
        (lambda d: d.pop("plant"), "/plant"),
    ],
)
def test_a_bad_spec_raises_spec_error_with_the_cli_message(tmp_path, problems, change, json_path):
    d = json.loads((problems / "yu2005_fig4.json").read_text())
    change(d)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(d))
    with pytest.raises(tsm_tune.SpecError) as e:
        tsm_tune.Spec.from_dict(d, file=str(path))
    assert e.value.file == str(path)
    assert e.value.json_path.startswith(json_path.rsplit("/", 1)[0] or "/")
    assert isinstance(e.value, ValueError) and isinstance(e.value, tsm_tune.InputError)
    cli = run_cli("analyze", path, expect=2)
    assert str(e.value) in cli.stderr


def test_a_missing_or_malformed_file_names_it(tmp_path):
    with pytest.raises(tsm_tune.SpecError, match="nope.json"):
        tsm_tune.Spec.load(str(tmp_path / "nope.json"))
    bad = tmp_path / "torn.json"
    bad.write_text('{"name": "x", ')
    with pytest.raises(tsm_tune.SpecError, match="torn.json"):
        tsm_tune.Spec.load(str(bad))


def test_from_dict_refuses_values_json_cannot_hold(problems):
    d = json.loads((problems / "yu2005_fig4.json").read_text())
    d["controller"]["k1"] = [float("nan"), 16]
    with pytest.raises(tsm_tune.InputError, match="/controller/k1/0"):
        tsm_tune.Spec.from_dict(d)


def test_numpy_values_are_accepted(problems):
    d = json.loads((problems / "yu2005_fig4.json").read_text())
    d["controller"]["k1"] = np.array([16.0, 16.0])
    d["controller"]["k2"] = [np.float64(16.0), np.int64(16)]
    assert tsm_tune.Spec.from_dict(d).to_dict()["controller"]["k1"] == [16.0, 16.0]


def test_gains_load_save_round_trip_byte_for_byte(tmp_path, reports):
    path = reports / "yu2005_tune" / "yu2005_fig4_tune.gains.json"
    gains = tsm_tune.Gains.load(str(path))
    assert gains.law == "continuous_tsm"
    values = gains.values
    assert set(values) == {"k1", "k2", "rho", "beta", "gamma"}
    assert values["k1"].dtype == np.float64 and values["k1"].shape == (2,)
    assert list(values["gamma"]) == json.loads(path.read_text())["gains"]["gamma"]
    out = tmp_path / "copy.gains.json"
    gains.save(str(out))
    assert out.read_bytes() == path.read_bytes()
    assert tsm_tune.Gains.from_dict(gains.to_dict()).to_dict() == gains.to_dict()


def test_gains_for_another_joint_count_raise_spec_error(reports, problems):
    spec = tsm_tune.Spec.load(str(problems / "panda_track.json"))
    gains = tsm_tune.Gains.load(str(reports / "yu2005_tune" / "yu2005_fig4_tune.gains.json"))
    with pytest.raises(tsm_tune.SpecError, match="7 values"):
        tsm_tune.analyze(spec, gains)


def test_save_to_an_unwritable_path_raises_output_error(reports):
    gains = tsm_tune.Gains.load(str(reports / "yu2005_tune" / "yu2005_fig4_tune.gains.json"))
    with pytest.raises(tsm_tune.OutputError):
        gains.save("/nonexistent-folder/x.gains.json")


@pytest.mark.parametrize("fmt", ["yaml", "json", "cpp"])
def test_export_equals_the_cli(reports, fmt):
    path = "reports/panda/panda_tune.gains.json"
    spec = tsm_tune.Spec.load("problems/panda_tune.json")
    ours = tsm_tune.Gains.load(path).export(fmt, spec=spec)
    assert ours == run_cli("export", path, "--format", fmt, "--spec",
                           "problems/panda_tune.json").stdout
    if fmt == "yaml":
        assert "panda_joint7" in ours


def test_export_refuses_a_bad_format_or_name(reports):
    gains = tsm_tune.Gains.load("reports/yu2005_tune/yu2005_fig4_tune.gains.json")
    with pytest.raises(tsm_tune.InputError, match="format"):
        gains.export("toml")
    with pytest.raises(tsm_tune.InputError, match="name"):
        gains.export("cpp", name="class")
