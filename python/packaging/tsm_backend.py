"""setuptools' PEP 517 build backend, with python/setup.py as the setup script.

The repository root keeps no setup.py; pyproject.toml names this module as its backend
(backend-path), and everything else is setuptools.build_meta's.
"""
import os

from setuptools import build_meta as _build_meta

SETUP_SCRIPT = os.path.join("python", "setup.py")  # relative to the root, the hooks' cwd


class _Backend(_build_meta._BuildMetaBackend):
    def run_setup(self, setup_script="setup.py"):
        super().run_setup(setup_script=SETUP_SCRIPT)


_BACKEND = _Backend()

get_requires_for_build_wheel = _BACKEND.get_requires_for_build_wheel
get_requires_for_build_sdist = _BACKEND.get_requires_for_build_sdist
prepare_metadata_for_build_wheel = _BACKEND.prepare_metadata_for_build_wheel
build_wheel = _BACKEND.build_wheel
build_sdist = _BACKEND.build_sdist
if hasattr(_BACKEND, "build_editable"):
    get_requires_for_build_editable = _BACKEND.get_requires_for_build_editable
    prepare_metadata_for_build_editable = _BACKEND.prepare_metadata_for_build_editable
    build_editable = _BACKEND.build_editable
