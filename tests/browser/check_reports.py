#!/usr/bin/python3
"""Opens each committed HTML report in headless Chromium and checks it as a reader sees it.

A page fails on:
  - an error on its console (console.error, an uncaught exception, a browser log entry of
    level error);
  - a figure that does not load: an <img> with naturalWidth 0, an <object>/<embed>/<iframe>
    or SVG <image>/<use> whose local file is missing, a local request that failed, an inline
    <svg> that draws nothing;
  - a main table that contradicts the JSON beside it (report_tables.py: which table, which
    fields, compared within the printed precision), or a row whose cells do not line up
    with the header.
Each page's screenshot goes to OUT/<name>.png: the whole page, a long one at a smaller scale
(down to half size), the image at most --max-height pixels high.

Exit status 0: every page passed; 1: a page failed; 77: Chromium is not installed (CTest
reads it as skipped); 2: the browser could not be driven.

  check_reports.py [--repo DIR] [--out DIR] [PAGE.html ...]

Without pages, the reports are the HTML files git tracks under DIR/reports (every HTML
file there when DIR is not a git checkout).
"""

import argparse
import base64
import json
import os
import signal
import subprocess
import sys
import time
import urllib.parse

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cdp  # noqa: E402
import report_tables  # noqa: E402

SKIP = 77
SHOT_PIXELS_HIGH = 8000  # a page up to this tall is shot at full size

# Runs in the page once it has loaded: what it shows, for the checks in Python.
INSPECT_JS = r"""
(() => {
  const abs = (u) => { try { return new URL(u, document.baseURI).href; } catch (e) { return String(u); } };
  const XLINK = 'http://www.w3.org/1999/xlink';
  const out = {title: document.title, images: [], embedded: [], svgs: [], refs: [], tables: [],
               width: document.documentElement.scrollWidth, viewport: window.innerWidth};
  for (const img of document.images) {
    out.images.push({src: img.currentSrc || img.src, complete: img.complete,
                     width: img.naturalWidth, height: img.naturalHeight});
  }
  for (const el of document.querySelectorAll('object, embed, iframe')) {
    const src = el.tagName === 'OBJECT' ? el.getAttribute('data') : el.getAttribute('src');
    const r = el.getBoundingClientRect();
    out.embedded.push({tag: el.tagName.toLowerCase(), src: src === null ? null : abs(src),
                       width: r.width, height: r.height});
  }
  for (const svg of document.querySelectorAll('svg')) {
    if (svg.parentElement && svg.parentElement.closest('svg')) continue;  // nested
    const r = svg.getBoundingClientRect();
    out.svgs.push({width: r.width, height: r.height,
                   shapes: svg.querySelectorAll('path, line, polyline, polygon, rect, circle, ' +
                                                'ellipse, text, image, use').length});
  }
  for (const el of document.querySelectorAll('*')) {
    for (const [name, value] of [['src', el.getAttribute('src')], ['data', el.getAttribute('data')],
                                 ['href', el.getAttribute('href')],
                                 ['xlink:href', el.getAttributeNS(XLINK, 'href')]]) {
      if (value === null || value === '') continue;
      if (el.tagName === 'OBJECT' && name !== 'data') continue;
      if (value.startsWith('#')) {
        if (!document.getElementById(decodeURIComponent(value.slice(1)))) {
          out.refs.push({tag: el.tagName.toLowerCase(), attr: name, url: value, missing_id: true});
        }
        continue;
      }
      out.refs.push({tag: el.tagName.toLowerCase(), attr: name, url: abs(value)});
    }
  }
  for (const t of document.querySelectorAll('table')) {
    const rows = Array.from(t.rows).map((r) => Array.from(r.cells).map((c) =>
        ({th: c.tagName === 'TH', text: c.innerText})));
    let headers = [], body = rows;
    if (rows.length && rows[0].every((c) => c.th)) { headers = rows[0].map((c) => c.text); body = rows.slice(1); }
    const r = t.getBoundingClientRect();
    out.tables.push({headers: headers, rows: body.map((row) => row.map((c) => c.text)),
                     width: r.width, left: r.left});
  }
  return JSON.stringify(out);
})()
"""


class PageFailure(Exception):
    pass


class Stop(BaseException):
    """The whole check's time is up, or a signal stopped it: no more pages."""


def local_path(url):
    """The file a file:// URL names (None for other schemes)."""
    parsed = urllib.parse.urlparse(url)
    if parsed.scheme != "file":
        return None
    return urllib.parse.unquote(parsed.path)


def open_tab(browser):
    """A new tab with the domains the checks listen to; returns (target, session)."""
    target = browser.send("Target.createTarget", {"url": "about:blank"})["targetId"]
    session = browser.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
    for domain in ("Runtime", "Log", "Network", "Page"):
        browser.send(domain + ".enable", session=session)
    browser.send("Emulation.setDeviceMetricsOverride",
                 {"width": browser.width, "height": browser.height, "deviceScaleFactor": 1,
                  "mobile": False}, session=session)
    return target, session


def close_tab(browser, target):
    try:
        browser.send("Target.closeTarget", {"targetId": target}, timeout=5)
    except (cdp.CdpError, TimeoutError, OSError):
        pass


def check_page(browser, session, page, png, timeout, max_height):
    """Loads one page in the tab and checks it; png: where its screenshot goes (None: none).

    Returns (kind, problems, notes): the report kind, what fails the page, what to look at."""
    problems, notes = [], []
    url = "file://" + urllib.parse.quote(os.path.abspath(page))
    requests = {}
    nav = browser.send("Page.navigate", {"url": url}, session=session, timeout=timeout)
    if nav.get("errorText"):
        raise PageFailure("navigation failed: %s" % nav["errorText"])
    loaded = False
    deadline = time.monotonic() + timeout

    def handle(event):
        nonlocal loaded
        if event.get("sessionId") != session:
            return
        method, params = event["method"], event.get("params", {})
        if method == "Page.loadEventFired":
            loaded = True
        elif method == "Inspector.targetCrashed":
            raise PageFailure("the page's renderer crashed")
        elif method == "Network.requestWillBeSent":
            requests[params["requestId"]] = params["request"]["url"]
        elif method == "Network.loadingFailed":
            problems.append("request failed: %s (%s)" % (
                requests.get(params["requestId"], "?"), params.get("errorText")))
        elif method == "Network.responseReceived":
            status = params["response"].get("status", 0)
            if params["response"]["url"].startswith("http") and status >= 400:
                problems.append("request %s: HTTP %d" % (params["response"]["url"], status))
        elif method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
            text = " ".join(str(a.get("value", a.get("description", ""))) for a in params["args"])
            problems.append("console.%s: %s" % (params["type"], text))
        elif method == "Runtime.exceptionThrown":
            d = params["exceptionDetails"]
            problems.append("uncaught exception: %s" % (
                d.get("exception", {}).get("description") or d.get("text")))
        elif method == "Log.entryAdded" and params["entry"].get("level") == "error":
            e = params["entry"]
            problems.append("browser log error (%s): %s %s" % (
                e.get("source"), e.get("text"), e.get("url", "")))

    while not loaded and time.monotonic() < deadline:
        for event in browser.events(min(0.5, max(0.0, deadline - time.monotonic()))):
            handle(event)
            if loaded:
                break
    if not loaded:
        raise PageFailure("no load event within %.0f s" % timeout)
    # Late errors (timers, fonts), then the page as rendered.
    browser.send("Runtime.evaluate", {
        "expression": "document.fonts.ready.then(() => new Promise((r) => "
                      "requestAnimationFrame(() => requestAnimationFrame(r))))",
        "awaitPromise": True}, session=session, timeout=timeout)
    for event in browser.events(0.3):
        handle(event)
    result = browser.send("Runtime.evaluate", {"expression": INSPECT_JS, "returnByValue": True},
                          session=session, timeout=timeout)
    if "exceptionDetails" in result:
        raise PageFailure("inspection failed: %s" % result["exceptionDetails"].get("text"))
    seen = json.loads(result["result"]["value"])

    for img in seen["images"]:
        if not img["complete"] or img["width"] == 0:
            problems.append("image not loaded (naturalWidth %d): %s" % (img["width"], img["src"]))
    for el in seen["embedded"]:
        if not el["src"]:
            problems.append("<%s> without a source" % el["tag"])
        elif el["width"] == 0 or el["height"] == 0:
            problems.append("<%s> shown with no size: %s" % (el["tag"], el["src"]))
    for ref in seen["refs"]:
        if ref.get("missing_id"):
            problems.append("<%s %s=%s>: no element with that id" % (ref["tag"], ref["attr"], ref["url"]))
            continue
        path = local_path(ref["url"])
        if path is not None and not os.path.exists(path.split("#")[0]):
            problems.append("<%s %s>: missing file %s" % (ref["tag"], ref["attr"], path))
    for i, svg in enumerate(seen["svgs"]):
        if svg["width"] == 0 or svg["height"] == 0 or svg["shapes"] == 0:
            problems.append("figure %d (inline svg) draws nothing: %.0f x %.0f px, %d shapes" % (
                i + 1, svg["width"], svg["height"], svg["shapes"]))
    if seen["width"] > seen["viewport"] + 1:
        notes.append("page wider than the %d px window: %d px" % (seen["viewport"], seen["width"]))
    for i, t in enumerate(seen["tables"]):
        if t["left"] + t["width"] > seen["viewport"] + 1:
            notes.append("table %d runs past the window's right edge (%.0f px wide)" % (i + 1, t["width"]))

    kind, expected = report_tables.expectations(page)
    if kind is None:
        problems.append("no JSON of a known kind beside the page (report_tables.KINDS): "
                        "its table is not checked")
    for e in expected:
        problems.extend(report_tables.compare(e, seen["tables"]))

    if png is None:
        return kind, problems, notes
    # The whole page; a long one at a smaller scale (at most half size), so that the
    # capture stays quick: rendering and encoding take time in proportion to its pixels.
    metrics = browser.send("Page.getLayoutMetrics", session=session)
    size = metrics.get("cssContentSize") or metrics["contentSize"]
    scale = min(1.0, max(0.5, SHOT_PIXELS_HIGH / size["height"]))
    height = min(int(size["height"]) + 1, int(max_height / scale))
    if height < size["height"]:
        notes.append("screenshot cut at %d of %d px" % (height, size["height"]))
    shot = browser.send("Page.captureScreenshot", {
        "format": "png", "captureBeyondViewport": True,
        "clip": {"x": 0, "y": 0, "width": browser.width, "height": height, "scale": scale}},
        session=session, timeout=max(timeout, 30))
    with open(png, "wb") as f:
        f.write(base64.b64decode(shot["data"]))
    return kind, problems, notes


def committed_reports(repo):
    reports = os.path.join(repo, "reports")
    try:
        out = subprocess.run(["git", "-C", repo, "ls-files", "-z", "--", "reports"],
                             check=True, capture_output=True, timeout=30).stdout.decode()
        pages = [os.path.join(repo, p) for p in out.split("\0") if p.endswith(".html")]
        if pages:
            return sorted(pages)
    except (OSError, subprocess.SubprocessError):
        pass
    pages = []
    for root, _, files in os.walk(reports):
        pages += [os.path.join(root, f) for f in files if f.endswith(".html")]
    return sorted(pages)


def shot_name(page, repo):
    rel = os.path.relpath(os.path.abspath(page), os.path.join(os.path.abspath(repo), "reports"))
    if rel.startswith(".."):
        rel = os.path.basename(os.path.dirname(os.path.abspath(page))) + "/" + os.path.basename(page)
    return rel[:-len(".html")].replace(os.sep, "_") + ".png"


def run(pages, repo, out, timeout=30.0, max_height=16000, quiet=False, screenshots=True):
    """Checks the pages in one browser; returns {page: (kind, problems, notes)}."""
    executable = cdp.find_chromium()
    if executable is None:
        return None
    os.makedirs(out, exist_ok=True)
    results = {}
    with cdp.Browser(executable, log_path=os.path.join(out, "chromium.log")) as browser:
        version = browser.send("Browser.getVersion", timeout=60)  # the browser is up
        if not quiet:
            print("%s (%s), headless, %d x %d px window" % (
                version.get("product"), executable, browser.width, browser.height))
        tab = None
        for page in pages:
            start = time.monotonic()
            png = os.path.join(out, shot_name(page, repo)) if screenshots else None
            if tab is None:  # one tab for the pages, a new one after a page that failed to load
                tab = open_tab(browser)
            try:
                kind, problems, notes = check_page(browser, tab[1], page, png, timeout, max_height)
            except (PageFailure, cdp.CdpError, TimeoutError) as e:
                kind, problems, notes = None, ["%s: %s" % (type(e).__name__, e)], []
                close_tab(browser, tab[0])
                tab = None
            results[page] = (kind, problems, notes)
            if not quiet:
                rel = os.path.relpath(page, repo)
                status = "FAIL" if problems else "ok"
                print("%-4s %-55s %-14s %5.1f s  %s" % (status, rel, kind or "?",
                                                       time.monotonic() - start, png or ""))
                for p in problems:
                    print("       error: " + p)
                for n in notes:
                    print("       note: " + n)
                sys.stdout.flush()
    return results


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repo", default=os.path.normpath(os.path.join(here, "..", "..")))
    ap.add_argument("--out", default="browser_reports", help="folder for the screenshots")
    ap.add_argument("--timeout", type=float, default=30.0, help="seconds per page")
    ap.add_argument("--total-timeout", type=float, default=240.0, help="seconds for all pages")
    ap.add_argument("--max-height", type=int, default=16000, help="screenshot height cap [px]")
    ap.add_argument("pages", nargs="*")
    args = ap.parse_args()

    def expired(signum, frame):
        raise Stop("the whole check took more than %.0f s" % args.total_timeout)

    signal.signal(signal.SIGALRM, expired)
    def stopped(signum, frame):
        raise Stop("stopped by signal %d" % signum)

    signal.signal(signal.SIGTERM, stopped)  # a kill: close the browser first
    signal.alarm(int(args.total_timeout))
    pages = args.pages or committed_reports(args.repo)
    if not pages:
        print("no HTML reports found under %s/reports" % args.repo)
        return 1
    start = time.monotonic()
    try:
        results = run(pages, args.repo, args.out, args.timeout, args.max_height)
    except (Stop, cdp.CdpError, TimeoutError, OSError) as e:
        print("could not drive the browser: %s" % e)
        log = os.path.join(args.out, "chromium.log")
        if os.path.exists(log):
            with open(log, errors="replace") as f:  # without the noise of a machine with no D-Bus
                lines = [line for line in f if "dbus" not in line]
            print("chromium.log, last lines:\n" + "".join(lines[-20:]))
        return 2
    if results is None:
        print("SKIP: chromium is not installed (tools/install_deps.sh installs it)")
        return SKIP
    failed = sum(1 for _, problems, _ in results.values() if problems)
    print("%d pages in %.1f s; screenshots in %s" % (len(results), time.monotonic() - start, args.out))
    print("%d passed, %d failed" % (len(results) - failed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
