"""Each report kind's main table, as its JSON says it should read.

A report folder holds the page and the JSON it was written from. For each
kind this module names the main table (by its header row), and for each row
the cells that the JSON fixes, column by column (by header text, so that the
order of the columns does not matter). compare() then checks the table the
browser rendered: the same rows, every column known, every number equal to
the JSON's within the precision it is printed with.

Kinds (the file beside the page tells which):
  robust          report.html + summary.json    table "Comparison", one row per variant
  falsify         report.html + falsify.json    "Search against random sampling" and the
                                                worst case's margins per joint and spec
  pareto          front.html + front.json       "The front", one row per point, then the spec's own
  rates           rates.html + rates.json       the sweep, continuous first, then by rate
  identification  report.html + identification.json   "Parameters", one row per parameter, and
                                                the torque residual, per model and logs
"""

import json
import math
import os
import re

# --- cells ------------------------------------------------------------------

_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|∞|\bnone\b")
NONE = "none"  # a value the page shows as the word "none" (the JSON's null where no value exists)
_NOT_A_NUMBER = {"∞", "–", "—", "-", "n/a", "nan", "inf", ""}


class Nums:
    """The numbers a cell shows, in order (None: infinite or missing, shown as ∞ or a dash)."""

    def __init__(self, values, text=None):
        self.values = list(values)
        self.text = text  # words the cell must also contain (e.g. "(knee)")

    def __repr__(self):
        return "Nums(%r%s)" % (self.values, ", %r" % self.text if self.text else "")


class Text:
    """A cell that reads exactly so (spaces normalised)."""

    def __init__(self, text):
        self.text = text

    def __repr__(self):
        return "Text(%r)" % self.text


class Anything:
    """A cell whose reference value is not at hand: not compared."""

    def __repr__(self):
        return "Anything()"


def normalise(text):
    return " ".join(text.replace("\u00a0", " ").split())


def tolerance(token):
    """Half a unit of the last digit the token prints, plus a rounding slack."""
    m = re.fullmatch(r"[-+]?(\d*)\.?(\d*)(?:[eE]([-+]?\d+))?", token)
    if not m:
        return 0.0
    decimals = len(m.group(2))
    exponent = int(m.group(3) or 0)
    return 0.5 * 10.0 ** (exponent - decimals) * (1 + 1e-9)


def numbers_in(text):
    return _NUMBER.findall(text)


def check_cell(text, expected):
    """None when the cell's text agrees with the expectation, else a message."""
    text = normalise(text)
    if isinstance(expected, Anything):
        return None
    if isinstance(expected, Text):
        return None if text == normalise(expected.text) else "reads %r, expected %r" % (
            text, expected.text)
    if expected.text and expected.text not in text:
        return "reads %r, expected it to contain %r" % (text, expected.text)
    tokens = numbers_in(text)
    if len(tokens) != len(expected.values):
        return "reads %r: %d numbers, expected %d (%s)" % (
            text, len(tokens), len(expected.values), _show(expected.values))
    for token, value in zip(tokens, expected.values):
        if value is NONE or token == NONE:
            if token != value:
                return "reads %r: %s where %s was expected" % (text, token, value)
            continue
        if value is None or (isinstance(value, float) and math.isinf(value)):
            if token != "∞":
                return "reads %r, expected ∞ or no value where the JSON has %s" % (text, value)
            continue
        if token == "∞":
            return "reads %r: ∞ where the JSON has %.6g" % (text, value)
        shown = float(token)
        if abs(shown - value) > tolerance(token) + 1e-12 * abs(value):
            return "reads %r: %s, the JSON has %.9g (tolerance %.3g)" % (
                text, token, value, tolerance(token))
    return None


def _show(values):
    return ", ".join("∞" if v is None else v if v is NONE else "%.6g" % v for v in values)


# --- tables -----------------------------------------------------------------

MAX_PROBLEMS = 12  # messages per table; a shifted table would otherwise list every cell


class Expected:
    """A table to find by its header row and the rows it must show."""

    def __init__(self, name, match, rows, label_column=0):
        self.name = name
        self.match = match  # header row (list of str) -> bool
        self.rows = rows    # list of {header: Nums | Text}; a header not in a row: not checked
        self.label_column = label_column


def compare(expected, tables):
    """Messages for what the rendered tables contradict in the expectation (empty: agrees)."""
    found = [t for t in tables if t["headers"] and expected.match([normalise(h) for h in t["headers"]])]
    if len(found) != 1:
        return ["%s: %d tables with its header row, expected 1" % (expected.name, len(found))]
    table = found[0]
    headers = [normalise(h) for h in table["headers"]]
    problems = []
    known = set()
    for row in expected.rows:
        known.update(row)
    unknown = [h for h in headers if h not in known]
    if unknown:
        problems.append("%s: columns not checked against the JSON: %s (tests/browser/report_tables.py "
                        "knows %s)" % (expected.name, unknown, sorted(known)))
    missing = sorted(known - set(headers))
    if missing:
        problems.append("%s: columns the JSON fills but the page lacks: %s" % (expected.name, missing))
    if len(table["rows"]) != len(expected.rows):
        problems.append("%s: %d rows, the JSON has %d" % (
            expected.name, len(table["rows"]), len(expected.rows)))
    for i, (cells, want) in enumerate(zip(table["rows"], expected.rows)):
        if len(cells) != len(headers):
            problems.append("%s row %d: %d cells under %d headers (misaligned)" % (
                expected.name, i + 1, len(cells), len(headers)))
            continue
        label = normalise(cells[expected.label_column])
        for header, cell in zip(headers, cells):
            if header not in want:
                continue
            message = check_cell(cell, want[header])
            if message:
                problems.append("%s row %d (%s), column %r: %s" % (
                    expected.name, i + 1, label, header, message))
    if len(problems) > MAX_PROBLEMS:
        problems[MAX_PROBLEMS:] = ["%s: %d more disagreements" % (
            expected.name, len(problems) - MAX_PROBLEMS)]
    return problems


# --- the kinds --------------------------------------------------------------

def _load(folder, name):
    with open(os.path.join(folder, name), encoding="utf-8") as f:
        return json.load(f)


def _percent(x):
    return None if x is None else 100.0 * x


def _percentile(variant, metric, at):
    for name, joints in variant["percentiles"].items():
        if name == metric:
            return [j.get(at) if j else None for j in joints]
    return []


def robust(folder):
    s = _load(folder, "summary.json")
    rows = []
    for v in s["variants"]:
        ok = v["success"]["overall"]
        a = v.get("analytic_check")
        c = v.get("certified_check")
        if c is None:
            certified = Text("n/a (continuous)")
        elif not c.get("certified"):
            certified = Text("none (no certificate)")
        else:
            certified = Nums([c["violation_count"], c["within_bound"]], " of ")
        rows.append({
            "variant": Text(v["label"]),
            "meets the specs [%, 95 % Wilson]":
                Nums([_percent(ok["rate"])] + [_percent(w) for w in ok["wilson95"]]),
            "per joint [%]": Nums([_percent(j["rate"]) for j in v["success"]["joints"]]),
            "p95 settle |q err| [s]": Nums(_percentile(v, "settle_time_q", "p95")),
            "p95 peak |tau| [N m]": Nums(_percentile(v, "peak_torque", "p95")),
            "p95 chattering [N m/s]": Nums(_percentile(v, "chattering_index", "p95")),
            "p99 final |q err| [rad]": Nums(_percentile(v, "final_abs_q_error", "p99")),
            "analytic violations [samples]":
                Nums([a["violation_count"], a["within_bound"]], " of ") if a
                else Text("n/a (no bound for this law)"),
            "certified violations [samples]": certified,
        })
    return [Expected("comparison table", lambda h: h[:1] == ["variant"], rows)]


def _margin_row(label, evaluations, margin, violations):
    return {
        "": Text(label),
        "evaluations": Nums([evaluations]),
        "least margin": Nums([margin["value"]]),
        "joint": Nums([margin["joint"]]),
        "spec": Text(margin["spec"]),
        "violations": Nums([violations]),
    }


def falsify(folder):
    f = _load(folder, "falsify.json")
    rows = [_margin_row("search (CMA-ES, IPOP)", f["evaluations"], f["worst"], f["violations"])]
    if f.get("random"):
        r = f["random"]
        rows.append(_margin_row("random sampling", r["samples"], r["worst"], r["violations"]))
    comparison = Expected("search against random sampling",
                          lambda h: "evaluations" in h and "least margin" in h, rows)
    per_joint = f["worst"]["per_joint"]
    specs = list(per_joint[0]) if per_joint else []
    margins = [dict({"joint": Nums([j + 1])}, **{s: Nums([m[s]]) for s in specs})
               for j, m in enumerate(per_joint)]
    worst = Expected("worst case margins",
                     lambda h: h[:1] == ["joint"] and sorted(h[1:]) == sorted(specs), margins)
    return [comparison, worst]


def pareto(folder):
    f = _load(folder, "front.json")
    objectives = f["objectives"]
    units = f.get("units") or [""] * len(objectives)
    heads = ["%s [%s]" % (o, u) if u else o for o, u in zip(objectives, units)]
    gain_names = list(f["points"][0]["gains"]) if f["points"] else []

    def row(label, point, knee=False):
        r = {"#": Nums(label, "(knee)") if knee else (Nums(label) if label else Text("spec's own"))}
        for head, o in zip(heads, objectives):
            r[head] = Nums([point["objectives"][o]])
        for g in gain_names:
            r[g] = Nums(point["gains"][g])
        return r

    rows = [row([p["index"]], p, p.get("knee", False)) for p in f["points"]]
    if f.get("baseline"):
        rows.append(row(None, f["baseline"]))
    return [Expected("front table", lambda h: h[:1] == ["#"], rows)]


def _worst_max(values):
    """The largest of a per-joint list; None (shown ∞) when any joint has none."""
    if not values:
        return 0.0
    if any(v is None for v in values):
        return None
    return max(values)


def _spec_q_error(folder, spec_name):
    """The spec's |q~| limits, from problems/NAME.json above the reports folder (None: not found)."""
    here = os.path.abspath(folder)
    while True:
        candidate = os.path.join(here, "problems", spec_name + ".json")
        if os.path.exists(candidate):
            with open(candidate, encoding="utf-8") as f:
                return json.load(f).get("specs", {}).get("q_error")
        parent = os.path.dirname(here)
        if parent == here:
            return None
        here = parent


def rates(folder):
    r = _load(folder, "rates.json")
    bounded = "final_abs_q_error_over_bound" in r["continuous"]["worst"]
    q_head = "final |q̃| / eq. (42)" if bounded else "final |q̃| [rad]"
    qd_head = "final |q̃̇| / eq. (41)" if bounded else "final |q̃̇| [rad/s]"
    s_head = "final |s| / Δ (33)" if bounded else "final |s|"
    q_error = None

    def row(point, label):
        w = point["worst"]
        suffix = "_over_bound" if bounded else ""
        out = {
            "sample rate [Hz]": label,
            "specs met": Text("yes" if point["meets_specs"] else "no"),
            "settle time [s]": Nums([_worst_max(w["settle_time"])]),
            q_head: Nums([_worst_max(w["final_abs_q_error" + suffix])]),
            qd_head: Nums([_worst_max(w["final_abs_qdot_error" + suffix])]),
            s_head: Nums([_worst_max(w["final_abs_s_over_delta" if bounded else "final_abs_s"])]),
            "peak |τ| [N·m]": Nums([_worst_max(w["peak_torque"])]),
            "chattering [N·m/s]": Nums([_worst_max(w["chattering_index"])]),
            "violated": Text(", ".join(point["violated"])),
        }
        if has_estimate:
            est = point.get("sampled_data_estimate")
            out["sampled-data estimate of |s| (est.)"] = (
                Nums([NONE if j["delta"] is None else j["delta"] for j in est]) if est
                else Text("—"))
        if has_certified:
            c = point.get("certified")
            if c is None:
                out["certified |q̃| / spec"] = Text("—")
            elif not c.get("certified"):
                out["certified |q̃| / spec"] = Text("none")
            elif q_error:
                out["certified |q̃| / spec"] = Nums(
                    [max(j["q_error"] / q for j, q in zip(c["joints"], q_error))])
            else:  # the spec's limits are not at hand: not compared
                out["certified |q̃| / spec"] = Anything()
        return out

    has_estimate = any("sampled_data_estimate" in p for p in r["rates"])
    has_certified = "min_certified_rate_hz" in r or any("certified" in p for p in r["rates"])
    if has_certified:
        q_error = _spec_q_error(folder, r["spec"])
    rows = [row(r["continuous"], Text("continuous"))]
    for p in r["rates"]:
        label = Nums([p["rate_hz"]], "(bisection)") if p.get("from") == "bisection" else Nums(
            [p["rate_hz"]])
        rows.append(row(p, label))
    return [Expected("sample rate table", lambda h: h[:1] == ["sample rate [Hz]"], rows)]


def identification(folder):
    r = _load(folder, "identification.json")
    rows = [{
        "parameter": Text(p["name"]),
        "unit": Text(p["unit"]),
        "URDF": Nums([p["urdf"]]),
        "identified": Nums([p["estimate"]]),
        # null: an unidentifiable parameter, which the data do not bound (a dash)
        "std. dev. (data alone)": Text("—") if p["std_dev"] is None else Nums([p["std_dev"]]),
        "prior share": Nums([p["prior_share"]]),
        "identifiable": Text("yes" if p["identifiable"] else "no"),
    } for p in r["parameters"]]
    residuals = []
    for m in r["residuals"]:
        for statistic, key in (("RMS", "rms"), ("99th percentile", "p99"), ("max", "max")):
            values = m["torque_residual"][key]
            row = {"model": Text(m["model"]), "logs": Text(m["logs"]), "statistic": Text(statistic)}
            row.update({"joint %d" % (j + 1): Nums([v]) for j, v in enumerate(values)})
            residuals.append(row)
    return [Expected("parameter table", lambda h: h[:1] == ["parameter"], rows),
            Expected("torque residual table", lambda h: h[:3] == ["model", "logs", "statistic"],
                     residuals)]


# The JSON beside a page names its kind.
KINDS = [
    ("summary.json", robust),
    ("falsify.json", falsify),
    ("front.json", pareto),
    ("rates.json", rates),
    ("identification.json", identification),
]


def expectations(page):
    """(kind, [Expected]) for a report page; kind None when no known JSON is beside it."""
    folder = os.path.dirname(os.path.abspath(page))
    for name, kind in KINDS:
        if os.path.exists(os.path.join(folder, name)):
            return kind.__name__, kind(folder)
    return None, []
