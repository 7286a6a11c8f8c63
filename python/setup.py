"""setup script of the tsm_tune module for pip (pyproject.toml; docs/python_install.md).

Run by setuptools' build backend from the repository root, not by hand. Its build_ext builds
CMake's target tsm_python (the module and the static libraries it links, no tests, no
tools) and puts into the wheel:
  tsm_tune.<EXT_SUFFIX>          the extension module
  tsm_tune.pyi                   its type stubs, beside it (editors, pyright)
  tsm_tune-stubs/__init__.pyi    the same stubs as a PEP 561 stub package, with
  tsm_tune-stubs/py.typed        its marker (mypy finds a module's stubs this way)

Environment:
  TSM_PIP_BUILD_DIR   an existing CMake build tree (e.g. build): the module is taken from
                      there, after `cmake --build DIR --target tsm_python` (a no-op when it
                      is up to date), and setuptools works in DIR/pip; without it, a fresh
                      Release tree in build-pip/cmake, and setuptools works in build-pip/
  CMAKE_BUILD_PARALLEL_LEVEL   parallel jobs of that build (default: the cores)
  TSM_CMAKE_ARGS      more options for the fresh tree's configure step
"""
import os
import pathlib
import re
import shlex
import shutil
import subprocess
import sys
import sysconfig

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent.parent
PYTHON = ROOT / "python"
REUSE = os.environ.get("TSM_PIP_BUILD_DIR")
# setuptools' own build folder and metadata: in the reused tree (DIR/pip), else in build-pip/,
# never in the root nor in CMake's build/.
PIP_BUILD = os.path.join(os.path.abspath(REUSE), "pip") if REUSE else str(ROOT / "build-pip")
os.makedirs(PIP_BUILD, exist_ok=True)


def version():
    text = (ROOT / "CMakeLists.txt").read_text()
    return re.search(r"project\(\s*tsm-tune\s+VERSION\s+([0-9.]+)", text).group(1)


def run(args, **kwargs):
    print("+ " + " ".join(shlex.quote(str(a)) for a in args), flush=True)
    subprocess.run([str(a) for a in args], check=True, **kwargs)


class CMakeBuild(build_ext):
    """Builds the module with CMake instead of compiling sources itself."""

    def build_extension(self, ext):
        if REUSE:
            tree = pathlib.Path(REUSE).resolve()
            if not (tree / "CMakeCache.txt").exists():
                sys.exit("TSM_PIP_BUILD_DIR=%s is not a configured CMake build tree" % REUSE)
        else:
            tree = pathlib.Path(PIP_BUILD, "cmake").resolve()
            if not (tree / "CMakeCache.txt").exists():
                generator = ["-G", "Ninja"] if shutil.which("ninja") else []
                run(["cmake", "-S", ROOT, "-B", tree, *generator, "-DCMAKE_BUILD_TYPE=Release",
                     "-DBUILD_TESTING=OFF", "-DTSM_BENCHMARKS=OFF", "-DTSM_PYTHON=ON",
                     "-DPython_EXECUTABLE=" + sys.executable,
                     *shlex.split(os.environ.get("TSM_CMAKE_ARGS", ""))])
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)
        run(["cmake", "--build", tree, "--target", "tsm_python", "-j", jobs])

        suffix = sysconfig.get_config_var("EXT_SUFFIX")
        module = tree / "python" / ("tsm_tune" + suffix)
        if not module.exists():
            found = sorted(p.name for p in (tree / "python").glob("tsm_tune*.so"))
            sys.exit("%s has no module for this interpreter (%s); it has %s" % (
                tree / "python", suffix, found or "none"))
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(module, target)
        stubs = PYTHON / "tsm_tune.pyi"
        shutil.copyfile(stubs, target.parent / "tsm_tune.pyi")
        package = target.parent / "tsm_tune-stubs"
        package.mkdir(exist_ok=True)
        shutil.copyfile(stubs, package / "__init__.pyi")
        shutil.copyfile(PYTHON / "packaging" / "py.typed", package / "py.typed")  # empty: complete


setup(
    version=version(),
    ext_modules=[Extension("tsm_tune", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    py_modules=[],
    packages=[],
    zip_safe=False,
    options={"build": {"build_base": PIP_BUILD}, "egg_info": {"egg_base": PIP_BUILD}},
)
