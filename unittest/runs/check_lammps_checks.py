#!/usr/bin/python3
"""LAMMPS's checks of a contribution, run from the pinned LAMMPS tree on a copy of it with CSPH
installed (tools/install_into.py): the scripts of tools/coding_standard (whitespace,
permissions, homepage, versiontags, errordocs, fmtlib), each on the whole tree as LAMMPS's
check-* CMake targets run them; doc/utils/check-styles.py and check-packages.py (every style
has a doc page, index entries and list entries; every package its place in the package
lists), from doc/ as doc/Makefile runs them; and the greps of doc/Makefile's char_check and
role_check.  The pinned tree itself passes all of them, so each finding is about a file of
CSPH or an entry that install_into.py added.  Fails on any finding.
Usage: check_lammps_checks.py LAMMPS_SOURCE_DIR SCRATCH_DIR"""
import pathlib
import re
import subprocess
import sys
import time

import lammps_tree

CODING_STANDARD = ("whitespace", "permissions", "homepage", "versiontags", "errordocs", "fmtlib")
# check-styles.py and check-packages.py exit with 0 whatever they find; these lines are findings
DOC_FINDING = re.compile(r"missing|Missing|incomplete|issue\(s\)|Have '\.\. include|Skipping")
# doc/Makefile: char_check (only printable ASCII in the pages) and role_check (roles and links
# written so that Sphinx resolves them); the last one also reads the C++ sources
PAGE_GREPS = (rb"[^ -~]", rb" :[a-z]+`", rb" `[^`]+<[a-z][^`]+`[^_]", rb":(ref|doc):[^`]",
              rb"(ref|doc)`[^`]")
DIRECTIVE_GREP = re.compile(rb"^ *\.\. [a-z0-9]+:(\s+.*|)$")


def run_script(script, args, cwd):
    run = subprocess.run([sys.executable, str(script)] + args, cwd=cwd, capture_output=True,
                         text=True)
    lines = [line for line in (run.stdout + run.stderr).splitlines() if line.strip()]
    return run.returncode, lines


def coding_standard(tree):
    """findings of tools/coding_standard/*.py; a clean tree gives no output and exit 0"""
    findings = []
    for name in CODING_STANDARD:
        code, lines = run_script(tree / "tools" / "coding_standard" / f"{name}.py", [str(tree)],
                                 tree)
        if code != 0 or lines:
            findings += [f"{name}.py: {line}" for line in lines] or [f"{name}.py: exit {code}"]
        print(f"{name}.py: {'clean' if code == 0 and not lines else 'FINDINGS'}")
    return findings


def doc_checks(tree):
    """findings of doc/utils/check-styles.py and check-packages.py"""
    findings = []
    for name in ("check-styles.py", "check-packages.py"):
        code, lines = run_script(pathlib.Path("utils") / name, ["-s", "../src", "-d", "src"],
                                 tree / "doc")
        found = [line for line in lines if DOC_FINDING.search(line)]
        if code != 0:
            found += lines[-5:] + [f"exit {code}"]
        findings += [f"{name}: {line}" for line in found]
        print(f"{name}: {'clean' if not found else 'FINDINGS'}")
    return findings


def grep_findings(paths, patterns):
    findings = []
    for path in paths:
        for number, line in enumerate(path.read_bytes().split(b"\n"), 1):
            if any(re.search(pattern, line) for pattern in patterns):
                findings.append(f"{path}:{number}: {line.decode(errors='replace')}")
    return findings


def doc_greps(tree):
    """findings of doc/Makefile's char_check and role_check"""
    pages = sorted((tree / "doc" / "src").glob("*.rst"))
    sources = sorted(p for pattern in ("*.cpp", "*.h", "*/*.cpp", "*/*.h")
                     for p in (tree / "src").glob(pattern))
    findings = grep_findings(pages, PAGE_GREPS)
    findings += grep_findings(pages + sources, (DIRECTIVE_GREP,))
    print(f"doc/Makefile char_check, role_check: {'clean' if not findings else 'FINDINGS'}")
    return [f"char_check/role_check: {line}" for line in findings]


def main():
    pinned, scratch = (pathlib.Path(p).resolve() for p in sys.argv[1:3])
    try:
        import yaml  # noqa: F401  (the coding_standard scripts read their settings with it)
    except ImportError:
        sys.exit("the scripts of tools/coding_standard need PyYAML (Debian: python3-yaml)")
    start = time.monotonic()
    tree = lammps_tree.installed_tree(pinned, scratch / "lammps")
    findings = coding_standard(tree) + doc_checks(tree) + doc_greps(tree)
    print(f"{len(findings)} finding(s) in {time.monotonic() - start:.1f} s")
    print("\n".join(findings))
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
