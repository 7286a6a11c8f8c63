"""rates(): the CLI's rates --json, the report folder, without the certificate, bad input."""
import json

import pytest
import tsm_tune

from conftest import ROOT, cli_json

SPEC = ROOT / "problems" / "yu2005_fig4_tune.json"


def test_equals_the_cli(tmp_path):
    spec = tsm_tune.Spec.load(str(SPEC))
    got = tsm_tune.rates(spec, rates=[1000], output=str(tmp_path / "out"), threads=2)
    assert got == cli_json("rates", SPEC, "--rates", "1000", "--json")
    assert got == json.loads((tmp_path / "out" / "rates.json").read_text())
    assert (tmp_path / "out" / "rates.html").exists()
    assert "certified" in got["rates"][0]


def test_without_the_certificate():
    got = tsm_tune.rates(tsm_tune.Spec.load(str(SPEC)), rates=[1000], certificate=False)
    assert "certified" not in got["rates"][0] and got["min_certified_rate_hz"] is None


def test_bad_rates_are_named():
    with pytest.raises(tsm_tune.InputError, match=r"rates\[1\]"):
        tsm_tune.rates(tsm_tune.Spec.load(str(SPEC)), rates=[1000, -5])
