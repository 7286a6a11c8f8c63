"""identify() and excite(): the CLI's JSON and files, and their bad input."""
import json

import pytest
import tsm_tune

from conftest import ROOT, cli_json, run_cli, write_spec


def log_entry(path, n):
    return {"file": str(path), "columns": {"t": "t", "q": [f"q_{j}" for j in range(1, n + 1)],
                                           "tau": [f"tau_{j}" for j in range(1, n + 1)]}}


@pytest.fixture(scope="module")
def identification_spec(tmp_path_factory):
    # A log of the PUMA 560 tracking task (the CLI's simulate --csv): identify
    # from its first run and validate on the same log; what is compared is the
    # CLI's file, not the fit.
    tmp = tmp_path_factory.mktemp("identify")
    log = tmp / "puma_log.csv"
    track = json.loads((ROOT / "problems" / "puma560_track.json").read_text())
    track["simulation"]["horizon"] = 2.0
    for section in ("plant", "nominal"):
        track[section]["file"] = str(ROOT / "robots" / "puma560.urdf")
    run_cli("simulate", write_spec(tmp, track, "track"), "--csv", log)
    spec = {"name": "puma_identify",
            "model": {"model": "urdf", "file": str(ROOT / "robots" / "puma560.urdf"),
                      "base_link": "base_link", "tip_link": "tool"},
            "logs": {"identify": [log_entry(log, 6)], "validate": [log_entry(log, 6)]},
            "estimate": {"friction": "viscous_coulomb"}}
    return write_spec(tmp, spec, "puma_identify")


def test_identify_equals_the_cli(identification_spec, tmp_path):
    cli = cli_json("identify", identification_spec, "-o", tmp_path / "cli", "--json")
    with pytest.warns(UserWarning, match="inertia"):  # the PUMA URDF's own warnings
        ours = tsm_tune.identify(str(identification_spec), str(tmp_path / "py"))
    assert ours == cli
    for name in ("identified.urdf", "identification.json", "disturbance.json"):
        assert (tmp_path / "py" / name).read_text() == (tmp_path / "cli" / name).read_text()


def test_excite_equals_the_cli(tmp_path):
    d = json.loads((ROOT / "examples" / "excite_panda.json").read_text())
    d["harmonics"] = 2
    d["period"] = 4.0
    d["evaluations"] = 60
    d["model"]["file"] = str(ROOT / "robots" / "panda.urdf")
    spec = write_spec(tmp_path, d, "small_excite")
    cli = cli_json("excite", spec, "-o", tmp_path / "cli", "--seed", 4, "--json")
    calls = []
    ours = tsm_tune.excite(str(spec), str(tmp_path / "py"), seed=4,
                           progress=lambda done, total, unit: calls.append(unit))
    assert ours == cli
    assert ours["seed"] == 4
    assert calls and set(calls) == {"evaluations"}
    assert (tmp_path / "py" / "excitation.csv").read_text() == \
        (tmp_path / "cli" / "excitation.csv").read_text()


def test_bad_input_raises(tmp_path):
    with pytest.raises(tsm_tune.SpecError, match="missing.json"):
        tsm_tune.identify(str(tmp_path / "missing.json"), str(tmp_path / "out"))
    with pytest.raises(tsm_tune.SpecError, match="missing.json"):
        tsm_tune.excite(str(tmp_path / "missing.json"), str(tmp_path / "out"))
