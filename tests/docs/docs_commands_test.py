#!/usr/bin/env python3
"""Every tsm-tune command line in a code block of README.md, docs/*.md and reports/*/README.md
names a command and
options the CLI has (its --help), and every repository file it reads exists: a manual that names
an option the tool does not know fails here instead of at a user's terminal.

Usage: docs_commands_test.py TSM_TUNE [ROOT]   (CTest: docs_commands)
"""
import pathlib
import re
import shlex
import subprocess
import sys

COMMANDS = {"analyze", "simulate", "robust", "merge", "rates", "pick", "export", "identify", "excite", "falsify"}
# Placeholders of usage lines, not files.
PLACEHOLDERS = re.compile(r"^(SPEC|GAINS|DIR|OUT|FILE|NAME|LAW|R1)|[A-Z]{3,}")


def code_blocks(text):
    """The lines of each fenced code block, with backslash continuations joined."""
    for block in re.findall(r"^\s*```[a-z]*\n(.*?)^\s*```", text, re.S | re.M):
        joined = re.sub(r"\\\n\s*", " ", block)
        yield from joined.splitlines()


def command_lines(line):
    """The tsm-tune invocations of a shell line, as argument lists (after the program)."""
    line = line.split("#", 1)[0] if not line.lstrip().startswith("#") else ""
    for part in re.split(r"&&|\|\||;|\|", line):
        try:
            words = shlex.split(part)
        except ValueError:
            continue
        for i, w in enumerate(words):
            if w.endswith("tsm-tune") or w.endswith("tsm-tune}"):
                args = []
                for a in words[i + 1:]:
                    if a in (">", "2>", ">>") or a.startswith(">"):
                        break
                    args.append(a)
                yield args
                break


def options_of(cli, command):
    """The long and short options `tsm-tune [command] --help` lists."""
    args = [cli] + ([command] if command else []) + ["--help"]
    text = subprocess.run(args, capture_output=True, text=True, check=True).stdout
    return set(re.findall(r"(?<![\w-])(--?[A-Za-z][\w-]*)", text))


def main():
    cli = sys.argv[1]
    root = pathlib.Path(sys.argv[2] if len(sys.argv) > 2 else ".").resolve()
    known = {c: options_of(cli, c) for c in COMMANDS}
    known[None] = options_of(cli, None)
    failures, checked = [], 0
    docs = [root / "README.md", *sorted((root / "docs").glob("*.md")),
            *sorted((root / "reports").glob("*/README.md"))]
    for doc in docs:
        for line in code_blocks(doc.read_text()):
            for args in command_lines(line):
                if not args or args[0] in ("--help", "--version", "-h"):
                    continue
                command = args[0] if args[0] in COMMANDS else None
                rest = args[1:] if command else args
                checked += 1
                where = f"{doc.relative_to(root)}: `tsm-tune {' '.join(args)}`"
                if command is None and not (args[0].endswith(".json") or PLACEHOLDERS.search(args[0])
                                            or args[0].startswith("$")):
                    failures.append(f"{where}: no command '{args[0]}'")
                    continue
                for raw in rest:
                    a = raw.strip("[]().,|")  # usage lines: [--gains G], (--knee | ...)
                    option = a.split("=", 1)[0]
                    if option.startswith("-") and not re.fullmatch(r"-\d.*", option):
                        if option not in known[command]:
                            failures.append(f"{where}: option {option} is not one of "
                                            f"`tsm-tune {command or ''} --help`")
                    elif re.fullmatch(r"(problems|examples|robots|reports|tests)/[\w./-]+\.(json|urdf)",
                                      a) and not (root / a).exists():
                        failures.append(f"{where}: {a} does not exist")
    for f in failures:
        print("FAIL", f)
    print(f"{checked} command lines checked, {len(failures)} failures")
    if checked < 20:
        print("FAIL: fewer command lines than the manual has: is the parser broken?")
        return 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
