"""The type stubs (python/tsm_tune.pyi, installed beside the module) name exactly what the
module has: its functions and classes, and each class's methods and properties."""
import ast
import pathlib

import tsm_tune

STUB = pathlib.Path(__file__).resolve().parents[1] / "tsm_tune.pyi"
ERRORS = {"Error", "InputError", "SpecError", "OutputError", "InfeasibleError", "NotFoundError"}


def public(names):
    return {n for n in names if not n.startswith("_")}


def stub_members():
    """{name: set of member names, or None for a function} of the stub's module level."""
    members = {}
    for node in ast.parse(STUB.read_text()).body:
        if isinstance(node, ast.FunctionDef):
            members[node.name] = None
        elif isinstance(node, ast.ClassDef):
            members[node.name] = {
                n.name for n in node.body if isinstance(n, ast.FunctionDef)
            } | {n.target.id for n in node.body if isinstance(n, ast.AnnAssign)}
    return members


def test_the_module_names_are_the_stubs():
    assert public(stub_members()) == public(dir(tsm_tune))


def test_each_class_has_the_stubs_members():
    for name, members in stub_members().items():
        if members is None or name in ERRORS:  # exceptions: attributes set per instance
            continue
        assert public(members) == public(dir(getattr(tsm_tune, name))), name


def test_the_stubs_signatures_name_the_modules_arguments():
    # pybind11 writes the signature as the first line of each function's docstring.
    for node in ast.parse(STUB.read_text()).body:
        if not isinstance(node, ast.FunctionDef):
            continue
        signature = getattr(tsm_tune, node.name).__doc__.splitlines()[0]
        for arg in node.args.args:
            assert arg.arg + ":" in signature, (node.name, arg.arg, signature)
