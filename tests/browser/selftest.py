#!/usr/bin/python3
"""Shows that check_reports.py catches what it is for: a broken page fails, a sound one passes.

Copies committed report folders into a temporary folder, plants one defect per copy (a
missing image, a corrupt image, a missing <object> file, console.error, an uncaught
exception, a wrong number in the main table, a dropped row, a row with a cell too few, an
empty figure), and checks every copy in one browser: each planted defect must fail with
the expected message, the untouched copies and a copy with a valid image must pass. Also
checks the cell comparison (report_tables.check_cell) on its own, without the browser.

Exit status 0: all as expected; 1: a defect went unnoticed or a sound page failed; 77:
Chromium is not installed.

  selftest.py [--repo DIR] [--out DIR]
"""

import argparse
import os
import re
import shutil
import sys
import tempfile

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cdp  # noqa: E402
import check_reports  # noqa: E402
import report_tables as rt  # noqa: E402


def unit_checks():
    """The cell comparison alone: (description, passed)."""
    cases = [
        ("4 digits agree", rt.check_cell("2.6 / 2.587", rt.Nums([2.599605, 2.5871])) is None),
        ("last digit off", rt.check_cell("2.6 / 2.588", rt.Nums([2.599605, 2.5871])) is not None),
        ("exponent form", rt.check_cell("1.633e+04", rt.Nums([16332.83])) is None),
        ("exponent form off", rt.check_cell("1.634e+04", rt.Nums([16332.83])) is not None),
        ("percent and interval", rt.check_cell("98.4 % [97.42 %, 99.01 %]",
                                               rt.Nums([98.4, 97.4199, 99.0149])) is None),
        ("a number too many", rt.check_cell("1 / 2 / 3", rt.Nums([1, 2])) is not None),
        ("infinity", rt.check_cell("∞", rt.Nums([None])) is None),
        ("infinity expected", rt.check_cell("5.89", rt.Nums([None])) is not None),
        ("none", rt.check_cell("none / 2.88", rt.Nums([rt.NONE, 2.8801])) is None),
        ("negative", rt.check_cell("-0.5803", rt.Nums([-0.5803203])) is None),
        ("sign", rt.check_cell("0.5803", rt.Nums([-0.5803203])) is not None),
        ("words required", rt.check_cell("29", rt.Nums([29], "(knee)")) is not None),
        ("text", rt.check_cell("n/a\u00a0(continuous)", rt.Text("n/a (continuous)")) is None),
        ("text differs", rt.check_cell("0 of 329", rt.Text("n/a (continuous)")) is not None),
    ]
    return cases


def plant(html, what):
    """The page's text with one defect (or a valid extra) planted."""
    body = html.index("<body>") + len("<body>")
    if what == "missing_image":
        return html[:body] + '\n<img src="figure_that_is_not_there.png" alt="">' + html[body:]
    if what == "corrupt_image":
        return html[:body] + '\n<img src="corrupt.png" alt="">' + html[body:]
    if what == "valid_image":
        return html[:body] + '\n<img src="valid.png" alt="" width="64">' + html[body:]
    if what == "missing_object":
        return html[:body] + '\n<object data="figure_that_is_not_there.svg" ' \
                             'type="image/svg+xml" width="100" height="100"></object>' + html[body:]
    if what == "console_error":
        return html[:body] + '\n<script>console.error("planted console error")</script>' + html[body:]
    if what == "exception":
        return html[:body] + '\n<script>undefined_function_planted()</script>' + html[body:]
    if what == "empty_figure":
        return re.sub(r'<div class="fig"><svg.*?</svg>', '<div class="fig"><svg width="400" '
                      'height="300"></svg>', html, count=1, flags=re.S)
    # The main table is the first <table> in the pages of the kinds used here (rates,
    # robust, pareto).
    start = html.index("<table>")
    end = html.index("</table>", start)
    table = html[start:end]
    rows = table.split("<tr>")
    if what == "wrong_number":
        # The first number after the label in the second data row, 1 % off.
        cells = rows[3].split("<td>")
        for k in range(2, len(cells)):
            m = re.search(r"\d+(?:\.\d+)?(?:e[-+]\d+)?", cells[k])
            if m:
                wrong = "%.4g" % (float(m.group(0)) * 1.01 + 1e-3)
                cells[k] = cells[k].replace(m.group(0), wrong, 1)
                break
        rows[3] = "<td>".join(cells)
    elif what == "dropped_row":
        del rows[3]
    elif what == "missing_cell":
        rows[2] = re.sub(r"<td>(?:(?!<td>).)*</td></tr>", "</tr>", rows[2], count=1, flags=re.S)
    else:
        raise ValueError(what)
    return html[:start] + "<tr>".join(rows) + html[end:]


# (defect, the report folder it is planted in, the regular expressions that its failure's
#  messages must match; None: the copy must pass)
CASES = [
    ("pristine", "yu2005_tune/rates_paper", None),
    ("pristine", "yu2005_pareto", None),
    ("valid_image", "yu2005_tune/rates_paper", None),
    ("missing_image", "yu2005_tune/rates_paper", r"image not loaded .*figure_that_is_not_there",
     r"request failed: .*figure_that_is_not_there.*ERR_FILE_NOT_FOUND"),
    ("corrupt_image", "yu2005_tune/rates_paper", r"image not loaded \(naturalWidth 0\).*corrupt.png"),
    ("missing_object", "yu2005_tune/rates_paper", r"missing file .*figure_that_is_not_there.svg"),
    ("console_error", "yu2005_tune/rates_paper", r"console.error: planted console error"),
    ("exception", "yu2005_tune/rates_paper", r"uncaught exception: .*undefined_function_planted"),
    ("empty_figure", "yu2005_tune/rates_paper", r"figure 1 \(inline svg\) draws nothing"),
    ("wrong_number", "yu2005_tune/rates_paper", r"sample rate table row 2 .*the JSON has"),
    ("wrong_number", "yu2005_robust", r"comparison table row 2 .*the JSON has"),
    ("dropped_row", "yu2005_pareto", r"front table: 63 rows, the JSON has 64"),
    ("missing_cell", "yu2005_tune/rates_paper", r"sample rate table row 1: .*misaligned"),
]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repo", default=os.path.normpath(os.path.join(here, "..", "..")))
    ap.add_argument("--out", default="browser_checker_selftest")
    args = ap.parse_args()

    failures = 0
    for name, ok in unit_checks():
        print("%-4s cell check: %s" % ("ok" if ok else "FAIL", name))
        failures += not ok
    if cdp.find_chromium() is None:
        print("SKIP: chromium is not installed (tools/install_deps.sh installs it)")
        return check_reports.SKIP

    work = tempfile.mkdtemp(prefix="tsm-browser-selftest-")
    try:
        # A tiny valid PNG for the "valid image" case: the first screenshot the checker takes.
        seed = os.path.join(work, "seed")
        shutil.copytree(os.path.join(args.repo, "reports", "yu2005_tune", "rates_paper"), seed)
        check_reports.run([os.path.join(seed, "rates.html")], work, os.path.join(work, "seed_shots"),
                          quiet=True)
        valid_png = [e.path for e in os.scandir(os.path.join(work, "seed_shots"))
                     if e.name.endswith(".png")][0]

        pages = []
        for i, (what, folder, *_) in enumerate(CASES):
            copy = os.path.join(work, "reports", "%02d_%s" % (i, what))
            shutil.copytree(os.path.join(args.repo, "reports", folder), copy)
            page = [f for f in os.listdir(copy) if f.endswith(".html")][0]
            path = os.path.join(copy, page)
            with open(path, encoding="utf-8") as f:
                html = f.read()
            if what != "pristine":
                html = plant(html, what)
            with open(path, "w", encoding="utf-8") as f:
                f.write(html)
            with open(os.path.join(copy, "corrupt.png"), "wb") as f:
                f.write(b"\x89PNG\r\n\x1a\n this is not an image")
            shutil.copy(valid_png, os.path.join(copy, "valid.png"))
            pages.append(path)
        results = check_reports.run(pages, work, args.out, quiet=True, screenshots=False)
        for (what, folder, *expect), page in zip(CASES, pages):
            kind, problems, _ = results[page]
            if expect == [None]:
                ok = not problems
                detail = "passes" if ok else "fails: " + "; ".join(problems)
            else:
                unmatched = [e for e in expect if not any(re.search(e, p) for p in problems)]
                ok = not unmatched
                shown = [next(p for p in problems if re.search(e, p)).split("\n")[0] for e in expect]
                detail = ("caught: " + " | ".join(shown)) if ok else (
                    "NOT caught (wanted /%s/); problems: %s" % (unmatched, problems or "none"))
            print("%-4s %-15s in %-24s %s" % ("ok" if ok else "FAIL", what, folder, detail))
            failures += not ok
    finally:
        shutil.rmtree(work, ignore_errors=True)
    total = len(unit_checks()) + len(CASES)
    print("%d passed, %d failed" % (total - failures, failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
