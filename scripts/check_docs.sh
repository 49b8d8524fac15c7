#!/usr/bin/env bash
# Checks that what README.md and docs/ name exists in the tree (issue 16), so that a stale
# reference fails CI instead of a reader:
#   - relative markdown links and images resolve to files, and #anchors to a heading of the
#     target file (GitHub's heading ids);
#   - commit hashes (7-40 hex digits in backticks, after the word "commit", or in a table
#     column headed "commit") name commits of this repository (skipped, with a message, outside
#     a git checkout or in a shallow clone);
#   - programs named `jampack-*`, `build*/bin/X` or `trace-relaxation` are executable targets of
#     examples/, bench/ or fuzz/CMakeLists.txt;
#   - repository paths named in the text (scripts/X, bench/X, examples/X, tests/X, docs/X,
#     include/X, fuzz/X, cmake/X) exist;
#   - no absolute machine paths (/root, /home/, /work/, /mnt/, /Users/, /tmp/): commands in the
#     docs must run from any clone (scratch space is `mktemp -d`, install prefixes /opt or /usr).
#
#   scripts/check_docs.sh [repository root]      (default: this script's repository)
# Exit 0 when everything resolves, 1 with one line per problem otherwise. Needs python3.
set -euo pipefail
root=${1:-"$(cd "$(dirname "$0")/.." && pwd)"}
cd "$root"
command -v python3 > /dev/null 2>&1 || { echo "check_docs.sh: python3 not found (apt-get install -y python3)" >&2; exit 1; }

hashes=on
if ! git -C "$root" rev-parse --git-dir > /dev/null 2>&1; then
  echo "check_docs.sh: $root is not a git checkout; skipping the commit-hash check"
  hashes=off
elif [ "$(git -C "$root" rev-parse --is-shallow-repository 2> /dev/null)" = true ]; then
  echo "check_docs.sh: shallow clone; skipping the commit-hash check (git fetch --unshallow to run it)"
  hashes=off
fi

CHECK_HASHES=$hashes python3 - "$@" <<'PY'
import glob
import os
import re
import subprocess
import sys

docs = ["README.md"] + sorted(glob.glob("docs/*.md")) + sorted(glob.glob("examples/data/README.md"))
docs = [d for d in docs if os.path.isfile(d)]
problems = []


def problem(path, line, what):
    problems.append(f"{path}:{line}: {what}")


def split_code(text):
    """(prose, code) per line: prose with code spans and fenced blocks blanked, code the rest."""
    prose, code = [], []
    fence = None
    for line in text.split("\n"):
        m = re.match(r"^\s*(```|~~~)", line)
        if fence:
            prose.append("")
            code.append(line)
            if m and m.group(1) == fence:
                fence = None
            continue
        if m:
            fence = m.group(1)
            prose.append("")
            code.append(line)
            continue
        spans = re.findall(r"`[^`]*`", line)
        prose.append(re.sub(r"`[^`]*`", lambda s: " " * len(s.group(0)), line))
        code.append(" ".join(spans))
    return prose, code


def slug(heading):
    """GitHub's heading id: lower case, punctuation but '-' and '_' dropped, spaces to '-'."""
    h = re.sub(r"`", "", heading.strip().lower())
    h = re.sub(r"[^\w\- ]", "", h)
    return h.replace(" ", "-")


def anchors(path):
    seen, out = {}, set()
    text = open(path, encoding="utf-8").read()
    prose, _ = split_code(text)
    for raw, p in zip(text.split("\n"), prose):
        m = re.match(r"^(#{1,6})\s+(.*?)\s*#*\s*$", raw)
        if not m or not p.strip():
            continue
        s = slug(m.group(2))
        n = seen.get(s, 0)
        seen[s] = n + 1
        out.add(s if n == 0 else f"{s}-{n}")
    return out


# Executable targets of the build.
targets = set()
for cm in ("examples/CMakeLists.txt", "bench/CMakeLists.txt", "fuzz/CMakeLists.txt"):
    if os.path.isfile(cm):
        for m in re.finditer(r"\b(?:add_executable|jampack_add_program|jampack_add_benchmark|jampack_add_fuzzer)\(\s*([A-Za-z0-9_.+-]+)",
                             open(cm).read()):
            if m.group(1) != "${name}":
                targets.add(m.group(1))


def target_exists(name):
    if any(c in name for c in "<>$"):
        return True  # a placeholder (fuzz_<target>, $prog)
    if "*" in name:
        rx = re.compile("^" + re.escape(name).replace(r"\*", ".*") + "$")
        return any(rx.match(t) for t in targets)
    return name in targets


hex_re = re.compile(r"^[0-9a-f]{7,40}$")


def looks_like_hash(s):
    """A bare `abc1234` in backticks: hex digits with a letter and a digit (not a number)."""
    return bool(hex_re.match(s)) and re.search(r"[a-f]", s) and re.search(r"[0-9]", s)


hash_refs = []  # (path, line, hash)
absolute = re.compile(r"(?<![\w.~-])(/root\b|/home/|/work/|/mnt/|/Users/|/tmp\b)[^\s`'\")]*")
repo_path = re.compile(r"(?<![\w./-])((?:scripts|bench|examples|tests|docs|include|fuzz|cmake)/[A-Za-z0-9_./-]*[A-Za-z0-9_])")
program = re.compile(r"(?<![\w/.-])(jampack-[a-z0-9]+(?:-[a-z0-9]+)*|trace-relaxation)\b")
binpath = re.compile(r"\bbuild[A-Za-z0-9_-]*/bin/([A-Za-z0-9_*<>$.-]+)")

for path in docs:
    text = open(path, encoding="utf-8").read()
    prose, code = split_code(text)
    here = os.path.dirname(path)
    raw_lines = text.split("\n")
    table_commit_col = None
    for i, (raw, p, c) in enumerate(zip(raw_lines, prose, code), start=1):
        # links and images, in prose only (code has lambdas and arrays)
        for m in re.finditer(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)", p):
            target = m.group(1)
            if re.match(r"^[a-z][a-z0-9+.-]*:", target):
                continue  # http:, https:, mailto:
            file, _, anchor = target.partition("#")
            dest = os.path.normpath(os.path.join(here, file)) if file else path
            if not os.path.exists(dest):
                problem(path, i, f"link target '{target}' does not exist ({dest})")
                continue
            if anchor and dest.endswith(".md") and anchor not in anchors(dest):
                problem(path, i, f"link '{target}': no heading with id '{anchor}' in {dest}")
        for m in re.finditer(r"<img\s[^>]*src=\"([^\"]+)\"", raw):
            if not re.match(r"^[a-z]+:", m.group(1)) and not os.path.exists(os.path.join(here, m.group(1))):
                problem(path, i, f"image '{m.group(1)}' does not exist")
        # commit hashes: in backticks, after "commit", or in a table column headed "commit"
        for m in re.finditer(r"`([0-9a-f]{7,40})`", raw):
            if looks_like_hash(m.group(1)):
                hash_refs.append((path, i, m.group(1)))
        for m in re.finditer(r"\bcommits?\s+\(?([0-9a-f]{7,40})\b", raw, re.I):
            if hex_re.match(m.group(1)):
                hash_refs.append((path, i, m.group(1)))
        if raw.lstrip().startswith("|"):
            cells = [x.strip() for x in raw.strip().strip("|").split("|")]
            if table_commit_col is None and "commit" in [x.lower() for x in cells]:
                table_commit_col = [x.lower() for x in cells].index("commit")
            elif table_commit_col is not None and table_commit_col < len(cells):
                cell = cells[table_commit_col].strip("`* ")
                if hex_re.match(cell):
                    hash_refs.append((path, i, cell))
        else:
            table_commit_col = None
        # programs
        for m in program.finditer(raw):
            if not target_exists(m.group(1)):
                problem(path, i, f"program '{m.group(1)}' is not a target of examples/, bench/ or fuzz/CMakeLists.txt")
        for m in binpath.finditer(raw):
            if not target_exists(m.group(1)):
                problem(path, i, f"'{m.group(0)}' is not a target of examples/, bench/ or fuzz/CMakeLists.txt")
        # repository paths
        for m in repo_path.finditer(raw):
            rel = m.group(1)
            if any(c in rel for c in "<>*$"):
                continue
            if not os.path.exists(rel) and not os.path.exists(os.path.join(here, rel)) \
                    and not os.path.exists(os.path.join("include/jampack", rel)):
                problem(path, i, f"'{rel}' does not exist in the tree")
        # absolute machine paths
        for m in absolute.finditer(raw):
            problem(path, i, f"absolute machine path '{m.group(0)}' (use a path relative to the clone, or mktemp -d)")

if os.environ.get("CHECK_HASHES") == "on":
    for path, line, h in hash_refs:
        ok = subprocess.run(["git", "cat-file", "-e", f"{h}^{{commit}}"], capture_output=True).returncode == 0
        if not ok:
            problem(path, line, f"commit '{h}' does not exist in this repository")

for p in problems:
    print(p)
checked = f"{len(docs)} files, {len(hash_refs)} commit references" + ("" if os.environ.get("CHECK_HASHES") == "on" else " (not resolved)")
if problems:
    print(f"check_docs.sh: {len(problems)} problem(s) in {checked}")
    sys.exit(1)
print(f"check_docs.sh: ok ({checked}; {len(targets)} program targets)")
PY
