"""Fails when a tracked doc, comment or script cites a repository file that does not exist, or cites DESIGN.md.

A citation is a path that starts with one of the repository's top-level folders (docs/..., engine/..., ...),
resolved against the repository root or the citing file's folder. Paths that builds and runs create, and
placeholders in usage text, are listed below with the reason.
"""
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FOLDERS = "docs|engine|server|client|protocol|tools|tests|scripts|models|idl|benchmarks|fuzz|python|docker|\\.ci"
CITATION = re.compile(r"(?<![\w/.])((?:" + FOLDERS + r")/[\w./-]*\w)")
NOT_FILES = (
    "fuzz/bin/", "fuzz/findings", "fuzz/corpus-short", "fuzz/cmap-cache",  # made by scripts/fuzz.sh
    "fuzz/fuzz_",  # a name prefix in scripts/fuzz.sh
    "models/NAME", "models/robots/NAME",  # placeholders in usage text
)
TEXT = re.compile(r"\.(md|cpp|hpp|h|py|sh|yaml|txt|idl|cmake)$|CMakeLists|Dockerfile")


def main():
    files = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True).stdout.split()
    problems = []
    for f in files:
        if not TEXT.search(f) or f.startswith("fuzz/corpus/") or f == "tests/docs/check_references.py":
            continue
        with open(os.path.join(ROOT, f), errors="replace") as fh:
            text = fh.read()
        if "DESIGN.md" in text:
            problems.append(f"{f}: cites DESIGN.md, which is not in the repository (docs/design.md is)")
        for m in CITATION.finditer(text):
            path = m.group(1).rstrip(".")
            if path.startswith(NOT_FILES) or "*" in path:
                continue
            if not (os.path.exists(os.path.join(ROOT, path)) or
                    os.path.exists(os.path.join(ROOT, os.path.dirname(f), path))):
                problems.append(f"{f}: cites {path}, which does not exist")
    for p in problems:
        print(p)
    print(f"{len(files)} tracked files read, {len(problems)} broken citations")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
