#!/usr/bin/env python3
"""Every file that README.md, CONTRIBUTING.md and docs/**/*.md point at is in the repository.

Usage: check_links.py REPO_ROOT. Checks, in each document:
- relative Markdown links and images, [text](path) and ![alt](path): the file exists
  (relative to the document) and lies inside the repository;
- paths cited in the text that start with one of the repository's top-level folders
  (scene/..., docs/..., data/...): they exist, relative to the repository root;
- source files cited by name alone (PhongModel.hpp, phong_model.glsl): some file in the
  repository has that name;
- no path leaves the repository (a ../ path that names no file of it) or names a
  machine's own folders (an absolute path under /work or /home).
Placeholders (<lib>, NAME, *, ...) are not files and are skipped. Prints one line per
fault, `FILE:LINE: what`, and exits 1 if there is any.
"""
import os
import re
import sys

SOURCE_EXTENSIONS = (".hpp", ".cpp", ".glsl", ".cmake", ".py", ".sh", ".md")
SKIP_DIRS = {".git", "build", "out"}
# <lib>, *Test.cpp, {a,b}, ... and upper-case words (NAME, DIR, T.md) stand for files.
PLACEHOLDER = re.compile(r"[<>*{}…]|\.\.\.|(^|/)[A-Z]+(/|\.|$)")
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
OUTSIDE = re.compile(r"(?<![\w.])(\.\./[\w./-]+|/work/[\w./-]*|/home/[\w./-]*)")


def repository_files(root):
    names, tops, folders = set(), set(), []
    for entry in os.listdir(root):
        # build*/ folders are build trees (build-asan, build-fuzz): their paths are outputs.
        if os.path.isdir(os.path.join(root, entry)) and entry not in SKIP_DIRS:
            if not entry.startswith(".") and not entry.startswith("build"):
                tops.add(entry)
    for folder, dirs, files in os.walk(root):
        dirs[:] = [d for d in dirs if d not in SKIP_DIRS and not d.startswith("build")]
        names.update(files)
        folders.append(folder)
    return names, tops, folders


def inside(root, path):
    root, path = os.path.realpath(root), os.path.realpath(path)
    return path == root or path.startswith(root + os.sep)


def check(root, doc, names, tops, folders):
    faults = []
    folders_alternation = "|".join(map(re.escape, sorted(tops)))
    cited = re.compile(r"(?<![\w./-])((?:%s)/[\w./+*{},<>…-]*)" % folders_alternation)
    bare = re.compile(r"(?<![\w./*{}<>-])([\w+-]+(?:%s))(?![\w/])" %
                      "|".join(map(re.escape, SOURCE_EXTENSIONS)))
    here = os.path.dirname(doc)
    rel = os.path.relpath(doc, root)
    for number, line in enumerate(open(doc, encoding="utf-8"), 1):
        for match in LINK.finditer(line):
            target = match.group(1).split("#", 1)[0]
            if not target or re.match(r"[a-z]+:", target):
                continue  # an anchor in the page, or a URL
            path = os.path.normpath(os.path.join(here, target))
            if not inside(root, path):
                faults.append(f"{rel}:{number}: link {target} leaves the repository")
            elif not os.path.exists(path):
                faults.append(f"{rel}:{number}: link {target}: no such file")
        for match in OUTSIDE.finditer(LINK.sub(" ", line)):
            # A ../ path must name a repository file from some folder of the repository
            # (a link from docs/, a quoted suite file's scene from data/regress/).
            path = match.group(1).rstrip(".,:;")
            if path.startswith("/") or not any(
                    inside(root, os.path.normpath(os.path.join(f, path))) and
                    os.path.exists(os.path.join(f, path)) for f in folders):
                faults.append(f"{rel}:{number}: {path} is outside the repository")
        for match in cited.finditer(LINK.sub(" ", line)):
            path = match.group(1).rstrip(".,:;")
            last = path.rstrip("/").rsplit("/", 1)[-1]
            # A path is a file (has an extension), a folder (ends in /) or nested (a/b/c);
            # "software/GL difference" is prose.
            is_path = "." in last or path.endswith("/") or path.count("/") >= 2
            if PLACEHOLDER.search(path) or not is_path:
                continue
            if not os.path.exists(os.path.join(root, path)):
                faults.append(f"{rel}:{number}: {path}: no such file in the repository")
        for match in bare.finditer(line):
            name = match.group(1)
            if PLACEHOLDER.search(name) or name in names or name + ".in" in names:
                continue  # .in: configured into the build tree under the name cited
            faults.append(f"{rel}:{number}: {name}: no file of that name in the repository")
    return faults


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
    names, tops, folders = repository_files(root)
    docs = [os.path.join(root, f) for f in ("README.md", "CONTRIBUTING.md")
            if os.path.exists(os.path.join(root, f))]
    docs += sorted(os.path.join(folder, f)
                   for folder, _, files in os.walk(os.path.join(root, "docs"))
                   for f in files if f.endswith(".md"))
    faults = [fault for doc in docs for fault in check(root, doc, names, tops, folders)]
    for fault in faults:
        print(fault)
    print(f"{len(docs)} documents, {len(faults)} faults")
    return 1 if faults else 0


if __name__ == "__main__":
    sys.exit(main())
