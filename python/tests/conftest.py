"""Shared helpers: the repository root and the CLI the module is compared with."""
import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
CLI = os.environ.get("TSM_TUNE_CLI", str(ROOT / "build" / "tools" / "tsm-tune"))
# In a sanitizer build the interpreter has the sanitizer's runtime preloaded;
# the CLI links its own, and two runtimes in one process refuse to start.
CLI_ENV = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD"}


def run_cli(*args, expect=0):
    """Runs tsm-tune with `args`; asserts its exit code is `expect`."""
    p = subprocess.run([CLI, *map(str, args)], cwd=ROOT, env=CLI_ENV, capture_output=True, text=True)
    assert p.returncode == expect, p.stderr + p.stdout
    return p


def cli_json(*args):
    """The JSON tsm-tune prints for `args` (with --json)."""
    return json.loads(run_cli(*args).stdout)


@pytest.fixture
def problems():
    return ROOT / "problems"


@pytest.fixture
def reports():
    return ROOT / "reports"


def write_spec(tmp_path, spec, name):
    """A spec dict as a file the CLI can read."""
    path = tmp_path / (name + ".json")
    path.write_text(json.dumps(spec))
    return path
