#!/usr/bin/env python3
"""The spec fields the manual names are the ones the parser knows, both ways: of the problem spec,
the identification spec (`tsm-tune identify ID.json`) and the excitation spec (`tsm-tune excite
EXC.json`).

1. The parser's keys. For every section of each spec format (and every model, reference type and
   signal type of a problem spec), a committed spec with an unknown key in that section is given
   to tsm-tune, which refuses it with `unknown key "..." (allowed here: a, b, c)`: that list is
   the section's keys. The `model` of an identification or excitation spec is the problem spec's
   URDF model block less `torque_limit`, `engine` and `mujoco`, as `nominal` is: its keys must be
   documented for `plant` (urdf); a validation log's (`logs.validate`) for `logs.identify`.
2. The spec-field tables of README.md and docs/*.md: a table whose first header cell is
   "field of `SECTION`" (optionally followed by "(TYPE)") or "field of the spec" for a problem
   spec; "field of the identification spec", "field of the excitation spec" or "field of
   `SECTION` of the identification spec" (or excitation) for the other two; "field of a log" for
   `logs.identify` of the identification spec (every log of `logs.identify` and
   `logs.validate`). The first cell of each row names fields in backticks, relative to the
   section (`integrator.dt` is `dt` of `simulation.integrator`, `columns.q` is `q` of
   `logs.identify.columns`); a leading "TYPE:" limits the row to one model of `plant` or one
   `type` of a reference or disturbance signal. JSON-like keys in the second (type) cell, such
   as `{"samples": n}`, name the keys of that field's object. A documented field the parser
   refuses fails; so does a field the parser allows that no table documents, and a documented
   section the test has no probe for.
3. The ```json blocks of README.md and docs/*.md. Each must be JSON (a bare member such as
   `"plant": {...}` counts as one object); schemas of output files that are not strict JSON go
   in ```jsonc blocks, which are not read. A block whose keys are mostly the top-level keys of
   one spec format (as probed in 1; a tie goes to the problem spec, then the identification
   spec) is a spec of that format: a complete one (a problem spec with "name" and "plant"; an
   identification spec with "name", "model" and "logs"; an excitation spec with "name",
   "model" and both limits) is loaded as it is, a fragment is merged into a committed spec
   (`problems/yu2005_fig4_tune.json`; `panda_track.json` for a URDF plant,
   `yu2005_fig4_robust.json` for a robustness section; `examples/identify_panda.json`,
   `examples/excite_panda.json`; or the file an HTML comment
   `<!-- spec-base: problems/X.json -->` on the line before the block names, whose format is
   then the block's), and tsm-tune must accept it: tuning (`identify`, `excite`) is started with
   an output path that cannot be written (so the spec and its tuning section are read in full,
   then nothing runs: each command makes its output folder after reading the spec, and identify
   reads no log before it), and so is `robust` for a spec with a robustness section.

Usage: docs_spec_fields_test.py TSM_TUNE [ROOT]   (CTest: docs_spec_fields_test)
"""
import concurrent.futures
import copy
import itertools
import json
import os
import pathlib
import re
import subprocess
import sys
import tempfile

BOGUS = "zz_not_a_field"

TUNE = "problems/yu2005_fig4_tune.json"
ROBUST = "problems/yu2005_fig4_robust.json"
PLANAR = "problems/planar_2r_quintic.json"
URDF = "problems/panda_track.json"
IDENTIFY = "examples/identify_panda.json"
EXCITE = "examples/excite_panda.json"
SAMPLED = {"implementation": "sampled", "sample_rate_hz": 1000}
SINUSOIDS = {"type": "sinusoids", "terms": [{"amplitude": 0.1, "omega": 1}]}


def nominal_of(base):
    """A patch that gives the base's plant model as the nominal model."""
    def patch(spec):
        spec["nominal"] = {k: v for k, v in spec["plant"].items()
                           if k not in ("torque_limit", "engine", "mujoco")}
        return spec["nominal"]
    return patch


def at(*path, value=None, sampled=False):
    """A patch: put `value` (a dict, or a list of one dict) at `path`, return the dict to probe."""
    def patch(spec):
        if sampled:
            spec.setdefault("simulation", {}).update(SAMPLED)
        node = spec
        for key in path[:-1]:
            node = node.setdefault(key, {})
        if value is not None:
            node[path[-1]] = copy.deepcopy(value)
        target = node[path[-1]]
        return target[0] if isinstance(target, list) else target
    return patch


# The spec format each command reads.
FORMAT_OF = {"tune": "problem", "robust": "problem", "identify": "identification",
             "excite": "excitation"}
# The committed spec a fragment of each format is merged into, and the top-level keys a complete
# spec of it has.
BASE_OF = {"identification": IDENTIFY, "excitation": EXCITE}
COMPLETE = {"problem": {"name", "plant"}, "identification": {"name", "model", "logs"},
            "excitation": {"name", "model", "velocity_limit", "acceleration_limit"}}

# (section, type or None, base spec, patch returning the object to put the unknown key in,
#  the command that reads the section; its spec format is FORMAT_OF[command]). A section's path
#  has no array indices: the keys of `tuning.scenarios` are those of each scenario, the keys of
#  `logs.identify` those of each log.
PROBES = [
    ("", None, TUNE, lambda s: s, "tune"),
    ("plant", "hong2002_two_link", TUNE, at("plant"), "tune"),
    ("plant", "planar_2r", PLANAR, at("plant"), "tune"),
    ("plant", "urdf", URDF, at("plant"), "tune"),
    ("nominal", "hong2002_two_link", TUNE, nominal_of(TUNE), "tune"),
    ("nominal", "planar_2r", PLANAR, nominal_of(PLANAR), "tune"),
    ("nominal", "urdf", URDF, nominal_of(URDF), "tune"),
    ("plant.friction", None, TUNE, at("plant", "friction", value={"viscous": 0}), "tune"),
    ("plant.mujoco", None, URDF,
     lambda s: (s["plant"].update(engine="mujoco"), at("plant", "mujoco", value={})(s))[1], "tune"),
    ("reference", "sinusoid", TUNE, at("reference"), "tune"),
    ("reference", "sinusoids", TUNE, at("reference", value=SINUSOIDS), "tune"),
    ("reference", "setpoint", TUNE, at("reference", value={"type": "setpoint", "q": 0}), "tune"),
    ("reference", "quintic", PLANAR, at("reference"), "tune"),
    ("reference.terms", None, TUNE, lambda s: at("reference", value=SINUSOIDS)(s)["terms"][0],
     "tune"),
    ("initial_state", None, TUNE, at("initial_state"), "tune"),
    ("disturbance", None, TUNE, at("disturbance"), "tune"),
    ("disturbance.signals", "sinusoid", TUNE, at("disturbance", "signals"), "tune"),
    ("disturbance.signals", "constant", TUNE,
     at("disturbance", "signals", value=[{"type": "constant", "value": 1}]), "tune"),
    ("disturbance.signals", "step", TUNE,
     at("disturbance", "signals", value=[{"type": "step", "value": 1, "time": 1}]), "tune"),
    ("disturbance.signals", "noise", TUNE,
     at("disturbance", "signals", value=[{"type": "noise", "amplitude": 1, "band_hz": [1, 5]}]),
     "tune"),
    ("controller", None, TUNE, at("controller"), "tune"),
    ("margins", None, TUNE, at("margins"), "tune"),
    ("specs", None, TUNE, at("specs"), "tune"),
    ("simulation", None, TUNE, at("simulation"), "tune"),
    ("simulation.integrator", None, TUNE, at("simulation", "integrator", value={"method": "rk4"}),
     "tune"),
    ("simulation.measurement_noise", None, TUNE,
     at("simulation", "measurement_noise", value={"q": 0}, sampled=True), "tune"),
    ("simulation.delay", None, TUNE,
     at("simulation", "delay", value={"samples": 1}, sampled=True), "tune"),
    ("simulation.velocity_estimate", None, TUNE,
     at("simulation", "velocity_estimate", value={"filter": "first_order", "cutoff_hz": 50},
        sampled=True), "tune"),
    ("tuning", None, TUNE, at("tuning"), "tune"),
    ("tuning.objective", None, TUNE, at("tuning", "objective", value={"peak_torque": 1}), "tune"),
    ("tuning.box", None, TUNE, at("tuning", "box", value={"k1": [1.5, 60]}), "tune"),
    ("tuning.scenarios", None, TUNE, at("tuning", "scenarios", value=[{"name": "a"}]), "tune"),
    ("tuning.scenarios.initial_state", None, TUNE,
     lambda s: at("tuning", "scenarios", value=[{"name": "a", "initial_state": {"q": 3}}])(s)
     ["initial_state"], "tune"),
    ("tuning.deployment", None, TUNE, at("tuning", "deployment", value={"sample_rate_hz": 1000}),
     "tune"),
    ("tuning.pareto", None, TUNE,
     lambda s: (s["tuning"].update(objectives=["peak_torque", "chattering"]),
                at("tuning", "pareto", value={"population": 8})(s))[1], "tune"),
    ("tuning.falsify", None, TUNE, at("tuning", "falsify", value={"rounds": 1}), "tune"),
    ("robustness", None, ROBUST, at("robustness"), "robust"),
    ("robustness.disturbance", None, ROBUST, at("robustness", "disturbance"), "robust"),
    ("robustness.initial_state", None, ROBUST, at("robustness", "initial_state"), "robust"),
    ("robustness.measurement_noise", None, ROBUST, at("robustness", "measurement_noise"), "robust"),
    ("robustness.implementations", None, ROBUST,
     at("robustness", "implementations", value=[{"implementation": "continuous"}]), "robust"),
    # The identification spec (`tsm-tune identify`).
    ("", None, IDENTIFY, lambda s: s, "identify"),
    ("model", "urdf", IDENTIFY, at("model"), "identify"),
    ("logs", None, IDENTIFY, at("logs"), "identify"),
    ("logs.identify", None, IDENTIFY, at("logs", "identify"), "identify"),
    ("logs.validate", None, IDENTIFY, at("logs", "validate"), "identify"),
    ("logs.identify.columns", None, IDENTIFY, lambda s: s["logs"]["identify"][0]["columns"],
     "identify"),
    ("logs.identify.scale", None, IDENTIFY,
     lambda s: s["logs"]["identify"][0].setdefault("scale", {"tau": 1}), "identify"),
    ("estimate", None, IDENTIFY, at("estimate"), "identify"),
    ("filter", None, IDENTIFY, at("filter", value={}), "identify"),
    ("disturbance_bound", None, IDENTIFY, at("disturbance_bound", value={}), "identify"),
    # The excitation spec (`tsm-tune excite`).
    ("", None, EXCITE, lambda s: s, "excite"),
    ("model", "urdf", EXCITE, at("model"), "excite"),
    ("estimate", None, EXCITE, at("estimate"), "excite"),
]
# Sections documented with another's fields, as (format, section): the nominal model's and an
# identification or excitation spec's `model` ("the URDF model block of problem specs": the
# plant's fields except torque_limit, engine and mujoco) must be documented for the plant of the
# same model; a validation log's for an identification log.
DOCUMENTED_AS = {("problem", "nominal"): ("problem", "plant"),
                 ("identification", "model"): ("problem", "plant"),
                 ("excitation", "model"): ("problem", "plant"),
                 ("identification", "logs.validate"): ("identification", "logs.identify")}
# Table headers that name a section in words: "field of a log".
HEADER_SECTIONS = {"a log": ("identification", "logs.identify")}


class Tool:
    """Runs tsm-tune on specs written into a scratch copy of the repository's layout, so that
    relative paths (a URDF in ../robots/) resolve as they do for problems/."""

    def __init__(self, exe, root, scratch):
        self.exe, self.root, self.scratch = exe, root, scratch
        for d in ("robots", "examples", "reports"):
            os.symlink(root / d, scratch / d)
        (scratch / "problems").mkdir()
        (scratch / "not_a_folder").write_text("")
        self.count = itertools.count(1)  # thread-safe enough: next() on it is atomic in CPython

    def base(self, rel):
        return json.loads((self.root / rel).read_text())

    def write(self, spec):
        path = self.scratch / "problems" / f"doc_{next(self.count)}.json"
        path.write_text(json.dumps(spec))
        return path

    def run(self, spec, command):
        """(exit code, stderr) of reading `spec` by `command` ("tune", "robust", "identify" or
        "excite"), with an output path that cannot be written: a spec that reads ends there, with
        exit 2 (each command makes its output folder after reading the spec and before the work;
        identify reads no log before it)."""
        path = self.write(spec)
        out = self.scratch / "not_a_folder" / "out"
        args = [self.exe, str(path), "-o", str(out)] if command == "tune" else \
            [self.exe, command, str(path), "-o", str(out)]
        r = subprocess.run(args, capture_output=True, text=True, cwd=self.scratch, timeout=300)
        return r.returncode, r.stderr + r.stdout, str(self.scratch / "not_a_folder")

    def accepts(self, spec, command):
        code, text, out = self.run(spec, command)
        return code == 2 and out in text and "unknown key" not in text, text.strip()


def label(fmt, section, typ=None):
    """`section` (type) of a problem spec, or of the identification or excitation spec."""
    text = f"`{section}`" if section else f"the {'' if fmt == 'problem' else fmt + ' '}spec"
    if section and fmt != "problem":
        text += f" of the {fmt} spec"
    return text + (f" ({typ})" if typ else "")


def allowed_keys(tool, section, base, patch, command):
    spec = tool.base(base)
    target = patch(spec)
    target[BOGUS] = 1
    code, text, _ = tool.run(spec, command)
    m = re.search(r"(/[\w/]*)" + BOGUS + r": unknown key \"" + BOGUS +
                  r"\" \([^)]*?allowed here: ([^)]*)\)", text)
    what = label(FORMAT_OF[command], section)
    if code != 2 or not m:
        raise RuntimeError(f"probe of {what} ({base}): tsm-tune {command} did not refuse the "
                           f"unknown key as expected (exit {code}):\n{text}")
    path = re.sub(r"/\d+(?=/)", "", m.group(1)).strip("/").replace("/", ".")
    if path != section:
        raise RuntimeError(f"probe of {what}: the unknown key was reported at "
                           f"{path or 'the top level'}:\n{text}")
    return {k.strip() for k in m.group(2).split(",")}


def cells(row):
    """The cells of a Markdown table row (escaped pipes stay in their cell)."""
    parts = re.split(r"(?<!\\)\|", row.strip())
    return [p.strip() for p in parts[1:-1]]


def object_keys(text):
    """(path, key) for the keys of JSON-like objects in `text`, e.g. `{"a": {"b", "c"}}` gives
    ((), a), ((a,), b), ((a,), c): a quoted word right after `{` or `,` inside braces."""
    out, stack, pending = [], [], None  # stack of (bracket, key path)
    i = 0
    while i < len(text):
        c = text[i]
        if c == '"':
            j = text.index('"', i + 1) if '"' in text[i + 1:] else len(text)
            word = text[i + 1:j]
            before = text[:i].rstrip(" `")
            if stack and stack[-1][0] == "{" and before.endswith(("{", ",")) and \
                    re.fullmatch(r"[a-z_][a-z0-9_]*", word):
                path = stack[-1][1]
                out.append((path, word))
                pending = path + (word,)
            i = j + 1
            continue
        if c in "{[":
            path = pending if (c == "{" and pending is not None and
                               text[:i].rstrip(" `").endswith(":")) else \
                (stack[-1][1] if stack else ())
            stack.append((c, path))
        elif c in "}]" and stack:
            stack.pop()
        elif c == ",":
            pending = None
        i += 1
    return out


def table_section(head):
    """(format, section, type) a table's first header cell names, or None for another table."""
    m = re.fullmatch(r"field of (?:the spec|`([^`]+)`)(?:\s*\((\w+)\))?", head)
    if m:
        return "problem", m.group(1) or "", m.group(2)
    m = re.fullmatch(r"field of (?:`([^`]+)` of )?the (identification|excitation) spec", head)
    if m:
        return m.group(2), m.group(1) or "", None
    m = re.fullmatch(r"field of (.+)", head)
    if m and m.group(1) in HEADER_SECTIONS:
        return (*HEADER_SECTIONS[m.group(1)], None)
    return None


def documented_fields(docs, root):
    """{(format, section, type): {key: where}} from the spec-field tables; type None: every type;
    type "*": named as the parent of a dotted field (any type)."""
    found = {}

    def add(fmt, section, typ, key, where):
        found.setdefault((fmt, section, typ), {}).setdefault(key, where)

    tables = {fmt: 0 for fmt in COMPLETE}
    for doc in docs:
        lines = doc.read_text().splitlines()
        in_code = False
        section = None
        for n, line in enumerate(lines, 1):
            if re.match(r"^\s*```", line):
                in_code = not in_code
            if in_code or not line.lstrip().startswith("|"):
                section = None if not line.lstrip().startswith("|") else section
                continue
            row = cells(line)
            if not row:
                continue
            head = table_section(row[0])
            if head:
                fmt, section, table_type = head
                tables[fmt] += 1
                continue
            if section is None or re.fullmatch(r":?-+:?", row[0]):
                continue
            where = f"{doc.relative_to(root)}:{n}"
            m = re.match(r"^(\w+):\s", row[0])
            typ = m.group(1) if m else table_type
            for field in re.findall(r"`([A-Za-z_][A-Za-z0-9_.]*)`", row[0]):
                parts = field.split(".")
                sec = section
                for part in parts[:-1]:  # a dotted field names its parents: of any type
                    add(fmt, sec, "*", part, where)
                    sec = f"{sec}.{part}" if sec else part
                add(fmt, sec, typ if len(parts) == 1 else None, parts[-1], where)
                sec = f"{sec}.{parts[-1]}" if sec else parts[-1]
                # keys of this field's object in the type cell
                if len(row) > 1:
                    for path, key in object_keys(row[1]):
                        add(fmt, ".".join(p for p in (sec, *path) if p), None, key, where)
    return found, tables


def check_tables(docs, root, probes):
    failures = []
    documented, tables = documented_fields(docs, root)
    for fmt, least in {"problem": 10, "identification": 2, "excitation": 1}.items():
        if tables[fmt] < least:
            failures.append(f"only {tables[fmt]} spec-field tables of {label(fmt, '')} found: is "
                            f"the table parser broken?")
    types = {}
    for (fmt, section, typ), keys in probes.items():
        types.setdefault((fmt, section), set()).add(typ)
    # Every documented section and type has a probe.
    for (fmt, section, typ), keys in documented.items():
        probed = types.get(DOCUMENTED_AS.get((fmt, section), (fmt, section)))
        if probed is None:
            for key, where in keys.items():
                failures.append(f"{where}: `{section + '.' if section else ''}{key}` of "
                                f"{label(fmt, '')}: the test has no probe for "
                                f"{label(fmt, section)} (a misspelt section, or add a probe to "
                                f"PROBES)")
        elif typ not in (None, "*") and typ not in probed:
            for key, where in keys.items():
                failures.append(f"{where}: `{key}` of {typ} in {label(fmt, section)}: {typ} is no "
                                f"type of it the test probes "
                                f"({', '.join(sorted(map(str, probed)))})")
        elif typ != "*" and (fmt, section) in DOCUMENTED_AS and (fmt, section) in types:
            # documented with another section's fields, and named here too (`model.file`)
            union = set().union(*(probes[(fmt, section, t)] for t in types[(fmt, section)]))
            for key, where in keys.items():
                if key not in union:
                    failures.append(f"{where}: {label(fmt, section)}: the parser knows no field "
                                    f"`{key}` here")
    for (fmt, section, typ), allowed in sorted(probes.items(),
                                               key=lambda p: (p[0][:2], str(p[0][2]))):
        doc_fmt, doc_section = DOCUMENTED_AS.get((fmt, section), (fmt, section))
        typed = documented.get((doc_fmt, doc_section, typ), {}) if typ else {}
        common = documented.get((doc_fmt, doc_section, None), {})
        anywhere = documented.get((doc_fmt, doc_section, "*"), {})
        what = label(fmt, section, typ)
        if (fmt, section) not in DOCUMENTED_AS:
            for key, where in {**common, **typed}.items():
                if key not in allowed:
                    failures.append(f"{where}: {what}: the manual names field `{key}`, which the "
                                    f"parser does not know (allowed: {', '.join(sorted(allowed))})")
        for key in sorted(allowed - set(typed) - set(common) - set(anywhere)):
            failures.append(f"{what}: the parser allows `{key}`, which no spec-field table of "
                            f"the manual documents" +
                            (f" (for {label(doc_fmt, doc_section, typ)})"
                             if (fmt, section) in DOCUMENTED_AS else ""))
    for (fmt, section, typ), keys in documented.items():
        if typ == "*" and (fmt, section) in types:
            union = set().union(*(probes[(fmt, section, t)] for t in types[(fmt, section)]))
            for key, where in keys.items():
                if key not in union:
                    failures.append(f"{where}: {label(fmt, section)}: the parser knows no field "
                                    f"`{key}` here")
    return failures


def merge(base, fragment):
    """The fragment over the base; an object whose "model" or "type" differs replaces the
    base's instead of merging into it, and lists replace lists."""
    if not (isinstance(base, dict) and isinstance(fragment, dict)):
        return copy.deepcopy(fragment)
    if any(k in fragment and k in base and fragment[k] != base[k] for k in ("model", "type")):
        return copy.deepcopy(fragment)
    out = copy.deepcopy(base)
    for k, v in fragment.items():
        out[k] = merge(base[k], v) if k in base else copy.deepcopy(v)
    return out


def json_blocks(doc):
    """(line, text, base) of each ```json block; base: the spec-base comment before it."""
    lines = doc.read_text().splitlines()
    i = 0
    while i < len(lines):
        m = re.match(r"^(\s*)```json\s*$", lines[i])
        if m:
            start, body = i + 1, []
            i += 1
            while i < len(lines) and not re.match(r"^\s*```\s*$", lines[i]):
                body.append(lines[i])
                i += 1
            prev = lines[start - 2] if start >= 2 else ""
            b = re.search(r"<!--\s*spec-base:\s*(\S+)\s*-->", prev)
            yield start, "\n".join(body), b.group(1) if b else None
        i += 1


def parse_block(text):
    for candidate in (text, "{" + text + "}"):
        try:
            value = json.loads(candidate)
        except ValueError:
            continue
        if isinstance(value, dict):
            return value
    return None


def spec_format(keys, top_keys):
    """The spec format most of `keys` are top-level keys of (ties: the first of top_keys), or
    None: another file format (an output, a gains file)."""
    best = max(top_keys, key=lambda fmt: len(keys & top_keys[fmt]))
    return best if keys and len(keys & top_keys[best]) * 2 > len(keys) else None


def check_blocks(docs, root, tool, top_keys):
    """Failures, and the number of spec blocks of each format loaded."""
    failures, specs = [], {fmt: 0 for fmt in top_keys}
    for doc in docs:
        for line, text, base_name in json_blocks(doc):
            where = f"{doc.relative_to(root)}:{line}"
            value = parse_block(text)
            if value is None:
                failures.append(f"{where}: a ```json block that is not JSON (a schema with "
                                f"placeholders goes in a ```jsonc block)")
                continue
            keys = set(value)
            # A fragment whose keys several formats share (`model`, `estimate`) is of its base's.
            fmt = spec_format(set(tool.base(base_name)) if base_name else keys, top_keys)
            if fmt is None or spec_format(keys, top_keys) is None:
                continue
            specs[fmt] += 1
            unknown = keys - top_keys[fmt]
            if unknown:
                failures.append(f"{where}: a block of the {fmt} spec with unknown top-level "
                                f"key(s) {', '.join(sorted(unknown))}")
                continue
            if COMPLETE[fmt] <= keys:
                spec = value
            else:
                if base_name is None:
                    base_name = BASE_OF.get(fmt) or (
                        URDF if value.get("plant", {}).get("model") == "urdf" else
                        ROBUST if "robustness" in value else TUNE)
                spec = merge(tool.base(base_name), value)
            commands = {"problem": ["tune"] + (["robust"] if "robustness" in spec else []),
                        "identification": ["identify"], "excitation": ["excite"]}[fmt]
            for command in commands:
                ok, text_out = tool.accepts(spec, command)
                if not ok:
                    merged = "" if spec is value else f" (merged into {base_name})"
                    failures.append(f"{where}: tsm-tune {command} does not accept this block of "
                                    f"the {fmt} spec{merged}:\n    {text_out}")
                    break
    return failures, specs


def main():
    exe = str(pathlib.Path(sys.argv[1]).resolve())
    root = pathlib.Path(sys.argv[2] if len(sys.argv) > 2 else ".").resolve()
    docs = [root / "README.md", *sorted((root / "docs").glob("*.md"))]
    with tempfile.TemporaryDirectory(prefix="docs_spec_fields.") as scratch:
        tool = Tool(exe, root, pathlib.Path(scratch))
        # tsm-tune runs are independent: two at a time (most of the time is process start-up).
        with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
            found = pool.map(lambda p: allowed_keys(tool, p[0], p[2], p[3], p[4]), PROBES)
            probes = {(FORMAT_OF[p[4]], p[0], p[1]): keys for p, keys in zip(PROBES, found)}
        failures = check_tables(docs, root, probes)
        top_keys = {fmt: probes[(fmt, "", None)] for fmt in COMPLETE}
        block_failures, specs = check_blocks(docs, root, tool, top_keys)
        failures += block_failures
    for f in failures:
        print("FAIL", f)
    fields = sum(len(v) for v in probes.values())
    print(f"{len(probes)} sections probed ({fields} fields), spec blocks loaded: "
          f"{', '.join(f'{n} {fmt}' for fmt, n in specs.items())}; {len(failures)} failures")
    if specs["problem"] < 5:
        print("FAIL: fewer problem-spec blocks than the manual has: is the block parser broken?")
        return 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
