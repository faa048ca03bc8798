#!/usr/bin/env python3
"""Run the complete programs of the documentation, and compare what they print.

In README.md and docs/*.md, a fenced code block right after the line

    <!-- example: NAME -->

is written to NAME in a scratch folder of its document (blocks of one document
share it, so a shell example can compile the C program before it); a block
right after

    <!-- output: NAME -->

is what running NAME prints, compared line by line. NAME's suffix says how it
runs: .c (cc, linked to target/release/libtrampedach), .f (gfortran, fixed
form), .f90 (gfortran with the module fortran/trampedach.F90), .py (the Python
given, with the package installed), .sh (sh, in a folder that looks like the
repository's root to it, with HOME a scratch folder).

A block that is a complete program (C with main, Fortran with PROGRAM,
Python importing trampedach outside a doctest) and carries no example marker
fails the check: every complete program of the docs is run.

Usage: doc_examples.py [--update] REPO PYTHON [DOC ...]   (DOC: only these files)
--update rewrites each output block with what its program printed (for the
writer of a doc, after checking the output; make test never passes it).
"""

import os
import re
import shutil
import subprocess
import sys
import tempfile

FENCE = re.compile(r"^(\s*)(```+|~~~+)\s*([A-Za-z0-9_+-]*)")
MARK = re.compile(r"^<!--\s*(example|output):\s*(\S+)\s*-->\s*$")


def blocks(path):
    """(line, language, text, marker or None) of every fenced block."""
    lines = open(path, encoding="utf-8").read().split("\n")
    out, k = [], 0
    while k < len(lines):
        m = FENCE.match(lines[k])
        if not m:
            k += 1
            continue
        fence, lang, start = m.group(2), m.group(3).lower(), k
        body = []
        k += 1
        while k < len(lines) and not lines[k].strip().startswith(fence):
            body.append(lines[k])
            k += 1
        prev = start - 1
        while prev >= 0 and lines[prev].strip() == "":
            prev -= 1
        mark = MARK.match(lines[prev].strip()) if prev >= 0 else None
        out.append((start + 1, lang, "\n".join(body) + "\n", (mark.group(1), mark.group(2)) if mark else None))
        k += 1
    return out


def complete_program(lang, text):
    if lang == "c":
        return re.search(r"\bint\s+main\s*\(", text) is not None
    if lang in ("fortran", "f90", "f", "f77"):
        return re.search(r"^\s*program\b", text, re.I | re.M) is not None
    if lang in ("python", "py"):
        return "import trampedach" in text and ">>>" not in text
    return False


def environment(home):
    env = {k: v for k, v in os.environ.items() if not k.startswith("TRAMPEDACH_")}
    env["HOME"] = home
    return env


def build_and_run(repo, python, work, name, env):
    lib = os.path.join(repo, "target", "release")
    src = os.path.join(work, name)
    exe = os.path.join(work, os.path.splitext(name)[0])
    link = ["-L" + lib, "-ltrampedach", "-Wl,-rpath," + lib]
    if name.endswith(".c"):
        cmds = [["cc", "-std=c99", "-Wall", "-Wextra", "-Werror", "-I", os.path.join(repo, "include"), "-o", exe, src] + link + ["-lm"], [exe]]
    elif name.endswith(".f"):
        cmds = [["gfortran", "-std=legacy", "-Wall", "-Werror", "-o", exe, src] + link, [exe]]
    elif name.endswith(".f90"):
        mod = os.path.join(repo, "fortran", "trampedach.F90")
        cmds = [["gfortran", "-Wall", "-Werror", "-J", work, "-o", exe, mod, src] + link, [exe]]
    elif name.endswith(".py"):
        cmds = [[python, src]]
    elif name.endswith(".sh"):
        cmds = [["sh", src]]
    else:
        return None, "no rule for " + name
    root = os.path.join(work, "root")
    for cmd in cmds[:-1]:
        r = subprocess.run(cmd, cwd=work, env=env, capture_output=True, text=True)
        if r.returncode != 0:
            return None, "%s failed:\n%s%s" % (" ".join(cmd[:2]), r.stdout, r.stderr)
    r = subprocess.run(cmds[-1], cwd=root if name.endswith(".sh") else work, env=env, capture_output=True, text=True, timeout=600)
    if r.returncode != 0:
        return None, "exit %d:\n%s%s" % (r.returncode, r.stdout[-2000:], r.stderr[-2000:])
    return r.stdout, None


def root_like(repo, work):
    """A folder that looks like the repository's root to a shell example:
    links to what make install and the programs read, and the example files."""
    root = os.path.join(work, "root")
    os.makedirs(root, exist_ok=True)
    for entry in os.listdir(repo):
        if entry in (".git",):
            continue
        os.symlink(os.path.join(repo, entry), os.path.join(root, entry))
    return root


def rewrite(doc, rewrites):
    """Replace the bodies of the fenced blocks opening at the given lines."""
    lines = open(doc, encoding="utf-8").read().split("\n")
    for line, text in sorted(rewrites, reverse=True):
        start = line - 1
        fence = FENCE.match(lines[start]).group(2)
        end = start + 1
        while not lines[end].strip().startswith(fence):
            end += 1
        lines[start + 1:end] = text.rstrip("\n").split("\n")
    open(doc, "w", encoding="utf-8").write("\n".join(lines))
    print("updated %d output block(s) of %s" % (len(rewrites), doc))


def main():
    args = sys.argv[1:]
    update = args[:1] == ["--update"]
    if update:
        args = args[1:]
    repo, python = os.path.abspath(args[0]), os.path.abspath(args[1])
    docs = [os.path.join(repo, "README.md")]
    ddir = os.path.join(repo, "docs")
    docs += sorted(os.path.join(ddir, f) for f in os.listdir(ddir) if f.endswith(".md"))
    if len(args) > 2:
        docs = [os.path.join(repo, d) for d in args[2:]]
    passed = failed = 0
    scratch = tempfile.mkdtemp(prefix="trampedach-doc-")
    try:
        for doc in docs:
            rel = os.path.relpath(doc, repo)
            work = os.path.join(scratch, rel.replace("/", "_"))
            os.makedirs(os.path.join(work, "home"))
            root_like(repo, work)
            env = environment(os.path.join(work, "home"))
            outputs = {}
            rewrites = []
            for line, lang, text, mark in blocks(doc):
                if mark is None:
                    if complete_program(lang, text):
                        print("FAIL: %s:%d: a complete %s program with no '<!-- example: NAME -->' before it" % (rel, line, lang))
                        failed += 1
                    continue
                kind, name = mark
                if kind == "example":
                    with open(os.path.join(work, name), "w") as f:
                        f.write(text)
                    # Shell examples see the other files beside them.
                    shutil.copy(os.path.join(work, name), os.path.join(work, "root", name))
                    try:
                        out, err = build_and_run(repo, python, work, name, env)
                    except (OSError, subprocess.SubprocessError) as e:
                        out, err = None, "could not run: %s" % e
                    if err:
                        print("FAIL: %s:%d: %s: %s" % (rel, line, name, err))
                        failed += 1
                    else:
                        outputs[name] = out
                        passed += 1
                else:
                    if name not in outputs:
                        print("FAIL: %s:%d: output of %s, which did not run before it" % (rel, line, name))
                        failed += 1
                        continue
                    got = [l.rstrip() for l in outputs[name].rstrip("\n").split("\n")]
                    want = [l.rstrip() for l in text.rstrip("\n").split("\n")]
                    if got == want:
                        passed += 1
                    elif update:
                        rewrites.append((line, "\n".join(got) + "\n"))
                        passed += 1
                    else:
                        print("FAIL: %s:%d: %s printed:\n%s\n  but the doc says:\n%s" % (rel, line, name, "\n".join(got), "\n".join(want)))
                        failed += 1
            if rewrites:
                rewrite(doc, rewrites)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    print("doc examples (README.md, docs/*.md): %d passed, %d failed" % (passed, failed))
    sys.exit(1 if failed or passed == 0 else 0)


if __name__ == "__main__":
    main()
