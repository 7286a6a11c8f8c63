"""cmake --install puts an importable module under the prefix."""
import os
import pathlib
import subprocess
import sys

import pytest


def test_the_installed_module_imports(tmp_path):
    build = os.environ.get("TSM_BUILD_DIR")
    if not build:
        pytest.skip("TSM_BUILD_DIR is not set (CTest sets it)")
    subprocess.run(["cmake", "--install", build, "--prefix", str(tmp_path)], check=True,
                   capture_output=True)
    site = tmp_path / f"lib/python{sys.version_info.major}.{sys.version_info.minor}/dist-packages"
    modules = list(site.glob("tsm_tune*.so"))
    assert len(modules) == 1
    assert (site / "tsm_tune.pyi").exists()  # the type stubs beside it
    # ... and as a PEP 561 stub package with its marker (docs/python_install.md)
    assert (site / "tsm_tune-stubs" / "__init__.pyi").read_text() == (site / "tsm_tune.pyi").read_text()
    assert (site / "tsm_tune-stubs" / "py.typed").exists()
    env = dict(os.environ, PYTHONPATH=str(site))
    assert (tmp_path / "bin" / "tsm-tune").exists()
    out = subprocess.run([sys.executable, "-c", "import tsm_tune; print(tsm_tune.__file__, "
                          "tsm_tune.Spec.load('problems/yu2005_fig4.json').dof)"],
                         env=env, capture_output=True, text=True, check=True).stdout
    assert out.startswith(str(site)) and out.split()[-1] == "2"
