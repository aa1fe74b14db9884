#!/usr/bin/env python3
"""Library messages never name a command-line flag (CONTRIBUTING, issue 18): the string
literals of the libraries' sources hold no "--flag". The command line puts its flags in
front of what a library says (core::OptionError, core::MemoryBudget::setLimitOption).

usage: check_library_flags.py ROOT   (exit 1 and one line per literal found)
"""
import pathlib
import re
import sys

LIBRARIES = ["core", "scene", "software", "gl_reference", "renderers", "compare", "report",
             "diagnose", "perf"]
# Command lines a library starts a program with, not messages: perf runs the
# independent GL timer with its own flags.
ALLOWED = {"perf/src/ExternalTimer.cpp"}
LITERAL = re.compile(r'"(?:\\.|[^"\\\n])*"')
COMMENT = re.compile(r"//[^\n]*")
FLAG = re.compile(r"(?<![\w-])--[a-z][a-z-]*")


def main(root):
    root = pathlib.Path(root)
    faults = []
    for lib in LIBRARIES:
        for path in sorted((root / lib).rglob("*.[ch]pp")):
            rel = path.relative_to(root).as_posix()
            if rel in ALLOWED:
                continue
            for number, line in enumerate(path.read_text().splitlines(), 1):
                code = COMMENT.sub("", LITERAL.sub(lambda m: m.group(0).replace("//", ""), line))
                for literal in LITERAL.findall(code):
                    for flag in FLAG.findall(literal):
                        faults.append(f"{rel}:{number}: {flag} in {literal}")
    for fault in faults:
        print(fault)
    print(f"{len(faults)} flag names in library literals")
    return 1 if faults else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
