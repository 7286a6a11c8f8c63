#!/usr/bin/env python3
"""Every relative link of README.md, docs/*.md and reports/*/README.md resolves: the file (or
folder) exists, and a #fragment names a heading of the Markdown file it points to (GitHub's
anchors). Links inside code are not links and are skipped; http(s) and mailto links are not
checked.

Usage: docs_links_test.py [ROOT]   (CTest: docs_links_test)
"""
import pathlib
import re
import sys
import unicodedata

LINK = re.compile(r"!?\[(?:[^\]\\]|\\.)*\]\(([^()\s]+(?:\([^()\s]*\))?)(?:\s+\"[^\"]*\")?\)")
# A fenced code block: a line of three or more backticks and an info string without backticks,
# up to a line of at least as many backticks.
FENCE = re.compile(r"^[ \t]*(`{3,})[^`\n]*\n.*?^[ \t]*\1`*[ \t]*$", re.S | re.M)
HTML = re.compile(r"<(?:img|a)\s[^>]*?(?:src|href)=\"([^\"]+)\"", re.S)


def strip_code(text):
    """The text without fenced code blocks and inline code spans (kept as blank space)."""
    text = FENCE.sub(lambda m: "\n" * m.group(0).count("\n"), text)
    return re.sub(r"(`+)(?!`).*?(?<!`)\1(?!`)", lambda m: " " * len(m.group(0)), text, flags=re.S)


def slug(heading):
    """GitHub's anchor of a heading."""
    text = re.sub(r"`", "", heading.strip()).lower()
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)  # a link in a heading: its text
    kept = "".join(c for c in text
                   if c in " -_" or unicodedata.category(c)[0] in "LMN")
    return kept.replace(" ", "-")


def anchors(path):
    out, seen = set(), {}
    for line in strip_code_blocks_only(path.read_text()).splitlines():
        m = re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", line)
        if not m:
            continue
        s = slug(m.group(1))
        n = seen.get(s, 0)
        seen[s] = n + 1
        out.add(s if n == 0 else f"{s}-{n}")
    return out


def strip_code_blocks_only(text):
    return FENCE.sub("", text)


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    docs = [root / "README.md", *sorted((root / "docs").glob("*.md")),
            *sorted((root / "reports").glob("*/README.md"))]
    failures, checked = [], 0
    cache = {}
    for doc in docs:
        text = strip_code(doc.read_text())
        targets = [m.group(1) for m in LINK.finditer(text)] + [m.group(1) for m in HTML.finditer(text)]
        for target in targets:
            if re.match(r"^[a-z]+:", target):  # http:, https:, mailto:
                continue
            checked += 1
            where = f"{doc.relative_to(root)}: ({target})"
            path_part, _, fragment = target.partition("#")
            dest = (doc.parent / path_part).resolve() if path_part else doc
            if root not in dest.parents and dest != root:
                failures.append(f"{where}: points outside the repository")
                continue
            if not dest.exists():
                failures.append(f"{where}: {dest.relative_to(root)} does not exist")
                continue
            if fragment:
                if dest.suffix != ".md" or dest.is_dir():
                    failures.append(f"{where}: a #fragment on a file that is not Markdown")
                    continue
                if dest not in cache:
                    cache[dest] = anchors(dest)
                if fragment not in cache[dest]:
                    failures.append(f"{where}: no heading #{fragment} in {dest.relative_to(root)}")
    for f in failures:
        print("FAIL", f)
    print(f"{checked} links checked, {len(failures)} failures")
    if checked < 50:
        print("FAIL: fewer links than the manual has: is the parser broken?")
        return 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
