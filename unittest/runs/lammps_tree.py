"""A scratch copy of a LAMMPS source tree with CSPH put into it by tools/install_into.py, for the
checks that run LAMMPS's own tools and builds (check_lammps_checks.py, check_stock_tree.py).

The copy is made of hard links where the file system allows, in a fraction of a second for the
520 MB tree: install_into.py replaces the files it writes instead of writing through them, and
neither LAMMPS's checks nor its CMake build write into a source tree.  What must be written in
place (make yes-<pkg> copies and touches files in src/) gets a real copy (real_copy)."""
import os
import pathlib
import re
import shutil
import subprocess
import sys

REPO = pathlib.Path(__file__).resolve().parents[2]
INSTALL_INTO = REPO / "tools" / "install_into.py"
SUMMARY = re.compile(r"(\d+) written, (\d+) removed, (\d+) LAMMPS files edited")


def link_or_copy(source, dest):
    try:
        os.link(source, dest)
    except OSError:  # another file system, or one without hard links
        shutil.copy2(source, dest)


def fresh_copy(pinned, dest):
    """dest: a new copy of the tree pinned (hard links where possible)"""
    dest = pathlib.Path(dest)
    if dest.exists():
        shutil.rmtree(dest)
    dest.parent.mkdir(parents=True, exist_ok=True)
    shutil.copytree(pinned, dest, symlinks=True, copy_function=link_or_copy)
    return dest


def real_copy(source, dest):
    """dest: a copy of source whose files share nothing with it"""
    dest = pathlib.Path(dest)
    if dest.exists():
        shutil.rmtree(dest)
    shutil.copytree(source, dest, symlinks=True)
    return dest


def install(tree):
    """run install_into.py on tree; (files written, removed, LAMMPS files edited)"""
    run = subprocess.run([sys.executable, str(INSTALL_INTO), str(tree)], capture_output=True,
                         text=True)
    print(run.stdout + run.stderr, end="")
    match = SUMMARY.search(run.stdout)
    if run.returncode != 0 or not match:
        sys.exit(f"install_into.py failed on {tree} (exit {run.returncode})")
    return tuple(int(n) for n in match.groups())


def installed_tree(pinned, dest):
    """a fresh copy of pinned with CSPH installed into it"""
    tree = fresh_copy(pinned, dest)
    install(tree)
    return tree
