"""rates(): the CLI's rates --json, the report folder, without the certificate, bad input."""
import json

import pytest
import tsm_tune

from conftest import ROOT, cli_json, write_spec


@pytest.fixture(scope="module")
def tune_spec(tmp_path_factory):
    """The paper's design task over 3.5 s instead of 6 s (both bands are asked from 3 s on,
    which is still checked; what these tests compare does not depend on it)."""
    d = json.loads((ROOT / "problems" / "yu2005_fig4_tune.json").read_text())
    d["simulation"]["horizon"] = 3.5
    return write_spec(tmp_path_factory.mktemp("rates"), d, "yu2005_fig4_tune_short")


def test_equals_the_cli(tmp_path, tune_spec):
    spec = tsm_tune.Spec.load(str(tune_spec))
    got = tsm_tune.rates(spec, rates=[1000], output=str(tmp_path / "out"), threads=2)
    assert got == cli_json("rates", tune_spec, "--rates", "1000", "--json")
    assert got == json.loads((tmp_path / "out" / "rates.json").read_text())
    assert (tmp_path / "out" / "rates.html").exists()
    assert "certified" in got["rates"][0]


def test_without_the_certificate(tune_spec):
    got = tsm_tune.rates(tsm_tune.Spec.load(str(tune_spec)), rates=[1000], certificate=False)
    assert "certified" not in got["rates"][0] and got["min_certified_rate_hz"] is None


def test_bad_rates_are_named(tune_spec):
    with pytest.raises(tsm_tune.InputError, match=r"rates\[1\]"):
        tsm_tune.rates(tsm_tune.Spec.load(str(tune_spec)), rates=[1000, -5])
