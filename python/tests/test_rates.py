"""rates(): the CLI's rates --json, the report folder, without the certificate, bad input."""
import json

import pytest
import tsm_tune

from conftest import ROOT, cli_json


@pytest.fixture(scope="module")
def rates_spec():
    """The paper's task at 1 kHz: one scenario (a tuning spec runs four), and its specs met
    from 317 Hz, so that the bisection for the lowest rate is compared too."""
    return ROOT / "problems" / "yu2005_fig4_1khz.json"


def test_equals_the_cli(tmp_path, rates_spec):
    spec = tsm_tune.Spec.load(str(rates_spec))
    got = tsm_tune.rates(spec, rates=[1000], output=str(tmp_path / "out"), threads=2)
    assert got == cli_json("rates", rates_spec, "--rates", "1000", "--json")
    assert got == json.loads((tmp_path / "out" / "rates.json").read_text())
    assert (tmp_path / "out" / "rates.html").exists()
    assert "certified" in got["rates"][0] and got["min_sample_rate_hz"] is not None


def test_without_the_certificate(rates_spec):
    got = tsm_tune.rates(tsm_tune.Spec.load(str(rates_spec)), rates=[1000], certificate=False)
    assert "certified" not in got["rates"][0] and got["min_certified_rate_hz"] is None


def test_bad_rates_are_named(rates_spec):
    with pytest.raises(tsm_tune.InputError, match=r"rates\[1\]"):
        tsm_tune.rates(tsm_tune.Spec.load(str(rates_spec)), rates=[1000, -5])
