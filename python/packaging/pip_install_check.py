#!/usr/bin/python3
"""`pip install .` into a fresh virtual environment, then the installed module (CTest:
python_pip_install; docs/python_install.md).

  pip_install_check.py --source ROOT --build BUILD_DIR [--keep DIR]

Runs the documented commands with Debian's tools, offline:
  python3 -m venv --system-site-packages VENV
  TSM_PIP_BUILD_DIR=BUILD_DIR VENV/bin/pip install --no-build-isolation --no-index ROOT
The build tree's module is reused (its target is brought up to date, a no-op after a
build), so the check costs seconds, not the library's build. Then: the module, its stubs
beside it, the PEP 561 stub package with py.typed are in the environment's site-packages
and in pip's record of the install; `import tsm_tune` from the environment loads that copy
and loads a spec; nothing was written into the source tree.
LD_PRELOAD (a sanitizer build's runtime, set by CTest) applies to the import only.
"""
import argparse
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time


def run(args, env, cwd=None):
    start = time.monotonic()
    print("+ " + " ".join(str(a) for a in args), flush=True)
    out = subprocess.run([str(a) for a in args], env=env, cwd=cwd, capture_output=True, text=True)
    if out.returncode:
        sys.stdout.write(out.stdout + out.stderr)
        raise SystemExit("FAILED (exit %d): %s" % (out.returncode, " ".join(map(str, args))))
    print("  %.1f s" % (time.monotonic() - start), flush=True)
    return out.stdout


PROBE = """import tsm_tune
spec = tsm_tune.Spec.load("problems/yu2005_fig4.json")
reveal_type(spec)
tsm_tune.Spec.load(3)
"""


def check_types(python, work, env):
    """mypy, run from the environment, reads the installed stubs (skipped without mypy)."""
    if subprocess.run([python, "-c", "import mypy"], env=env, capture_output=True).returncode:
        print("mypy is not installed (python3-mypy): the stubs' use by a type checker not checked")
        return
    probe = work / "probe.py"
    probe.write_text(PROBE)
    start = time.monotonic()
    out = subprocess.run([python, "-m", "mypy", "--no-error-summary", "--cache-dir",
                          work / "mypy_cache", probe], env=env, capture_output=True, text=True,
                         cwd=work).stdout
    wanted = ['Revealed type is "tsm_tune.Spec"',
              'Argument 1 to "load" of "Spec" has incompatible type "int"; expected "str"']
    missing = [w for w in wanted if w not in out]
    if missing:
        raise SystemExit("FAILED: mypy did not read the installed stubs; it said:\n" + out)
    print("mypy reads the installed stubs (%.1f s)" % (time.monotonic() - start))


def source_tree_state(root):
    """What a build could leave in the source tree: the entries of the root and of python/."""
    return {p.relative_to(root).as_posix() for d in (root, root / "python") for p in d.iterdir()}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--source", required=True, type=pathlib.Path)
    ap.add_argument("--build", required=True, type=pathlib.Path)
    ap.add_argument("--keep", type=pathlib.Path, help="make the environment here and keep it")
    args = ap.parse_args()
    root = args.source.resolve()
    start = time.monotonic()

    env = dict(os.environ)
    preload = env.pop("LD_PRELOAD", None)  # not for pip and CMake: only the import needs it
    for name in ("PYTHONPATH", "PIP_INDEX_URL", "PIP_EXTRA_INDEX_URL", "PIP_FIND_LINKS"):
        env.pop(name, None)
    env["PIP_DISABLE_PIP_VERSION_CHECK"] = "1"
    env["PIP_NO_INPUT"] = "1"
    env["TSM_PIP_BUILD_DIR"] = str(args.build.resolve())

    work = args.keep or pathlib.Path(tempfile.mkdtemp(prefix="tsm-pip-"))
    venv = work / "venv"
    before = source_tree_state(root)
    try:
        run(["/usr/bin/python3", "-m", "venv", "--system-site-packages", venv], env)
        python = venv / "bin" / "python"
        run([venv / "bin" / "pip", "install", "--no-build-isolation", "--no-index", root], env)

        site = pathlib.Path(run([python, "-c", "import sysconfig; print(sysconfig.get_path('platlib'))"],
                                env).strip())
        suffix = run([python, "-c", "import sysconfig; print(sysconfig.get_config_var('EXT_SUFFIX'))"],
                     env).strip()
        expected = ["tsm_tune" + suffix, "tsm_tune.pyi", "tsm_tune-stubs/__init__.pyi",
                    "tsm_tune-stubs/py.typed"]
        missing = [f for f in expected if not (site / f).is_file()]
        if missing:
            raise SystemExit("FAILED: not installed in %s: %s" % (site, missing))
        stubs = (root / "python" / "tsm_tune.pyi").read_text()
        for f in ("tsm_tune.pyi", "tsm_tune-stubs/__init__.pyi"):
            if (site / f).read_text() != stubs:
                raise SystemExit("FAILED: %s is not python/tsm_tune.pyi" % f)
        record = run([venv / "bin" / "pip", "show", "--files", "tsm-tune"], env)
        unrecorded = [f for f in expected if f not in record]
        if unrecorded:
            raise SystemExit("FAILED: pip's record of the install lacks %s:\n%s" % (unrecorded, record))

        check_types(python, work, env)

        import_env = dict(env)
        if preload:
            import_env["LD_PRELOAD"] = preload
        out = run([python, "-c",
                   "import tsm_tune; print(tsm_tune.__file__); print(tsm_tune.__version__); "
                   "print(tsm_tune.Spec.load('problems/yu2005_fig4.json').dof)"],
                  import_env, cwd=root).split()
        if out[0] != str(site / ("tsm_tune" + suffix)) or out[2] != "2":
            raise SystemExit("FAILED: the environment imported %s (version %s), Spec.dof %s"
                             % (out[0], out[1], out[2]))
        print("imported %s, version %s; Spec.load(...).dof = %s" % (out[0], out[1], out[2]))

        added = sorted(source_tree_state(root) - before)
        if added:
            raise SystemExit("FAILED: the install wrote into the source tree: %s" % added)
    finally:
        if not args.keep:
            shutil.rmtree(work, ignore_errors=True)
    print("pip install . into a venv and the installed module: %.1f s" % (time.monotonic() - start))
    print("1 passed, 0 failed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
