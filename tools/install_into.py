#!/usr/bin/env python3
"""Put the CSPH package into a LAMMPS source tree, so that the tree's own builds know it like any
of its packages: cmake -D PKG_CSPH=on (cmake/Modules/Packages/CSPH.cmake finds Eigen3) and
make yes-csph / no-csph in src/; the /omp variants in src/OPENMP, built only while CSPH is on
(cmake: RegisterStylesExt; make: OPENMP's Install.sh, rerun through src/Depend.sh); the doc
pages in doc/src with the list and index entries that LAMMPS's doc checks read; the examples in
examples/PACKAGES/csph, materials.csph in potentials/ and the inputs of LAMMPS's force-style
tests in unittest/force-styles/tests.

Running it twice gives the same tree, and a rerun brings the tree up to date with this
repository (files of ours that are gone here are removed there).  A file is written only when
its content changes, and then as a new file renamed into place: a tree made with hard links
(cp -al) never changes the tree it links to.  The edits of LAMMPS's own files are insertions at
the sorted place of each list.

The ".. versionadded:: TBD" markers of the doc pages get the version of the tree, as a LAMMPS
release does with the markers of the pages it adds; --keep-tbd keeps them (a contribution to
LAMMPS's development branch must carry TBD).

Usage: install_into.py [--keep-tbd] LAMMPS_TREE"""
import argparse
import os
import pathlib
import re
import subprocess
import sys

REPO = pathlib.Path(__file__).resolve().parent.parent
# (folder or file in this repository, its place in a LAMMPS tree), more specific ones first
PLACES = (("src/CSPH/OPENMP", "src/OPENMP"), ("src/CSPH", "src/CSPH"),
          ("doc/src/Packages_csph.rst", None),  # merged into Packages_details.rst
          ("doc/src", "doc/src"), ("examples", "examples/PACKAGES/csph"),
          ("potentials/materials.csph", "potentials/materials.csph"),
          ("unittest/force-styles/tests", "unittest/force-styles/tests"),
          ("cmake/lammps-tree/CSPH.cmake", "cmake/Modules/Packages/CSPH.cmake"))
# folders of the tree that hold nothing but CSPH; elsewhere our files have "csph" in their names
OWN_FOLDERS = ("src/CSPH", "examples/PACKAGES/csph")
PENDING_TAG = re.compile(r"^(\s*\.\. +(?:versionadded|versionchanged|deprecated):: +)TBD\b",
                         re.MULTILINE)


def write_file(path, data, mode=0o644):
    """Give path the bytes data and the permission bits mode; True if that changed anything.
    Changes go to a new file renamed over the old one, never through the old file's inode."""
    if (path.is_file() and not path.is_symlink() and path.read_bytes() == data
            and path.stat().st_mode & 0o777 == mode):
        return False
    path.parent.mkdir(parents=True, exist_ok=True)
    temp = path.with_name(f".{path.name}.csph-new")
    temp.write_bytes(data)
    os.chmod(temp, mode)
    os.replace(temp, path)
    return True


def write_link(path, target):
    if path.is_symlink() and os.readlink(path) == target:
        return False
    path.parent.mkdir(parents=True, exist_ok=True)
    temp = path.with_name(f".{path.name}.csph-new")
    if temp.is_symlink() or temp.exists():
        temp.unlink()
    os.symlink(target, temp)
    os.replace(temp, path)
    return True


def repo_files(folder):
    """files under folder of this repository (relative to it) that git does not ignore"""
    try:
        listed = subprocess.run(["git", "-C", str(REPO), "ls-files", "-z", "--cached", "--others",
                                 "--exclude-standard", "--", folder], capture_output=True,
                                check=True).stdout.decode().split("\0")
    except (OSError, subprocess.CalledProcessError):  # not a git checkout: all but caches
        top = REPO / folder
        found = top.rglob("*") if top.is_dir() else [top]
        listed = [str(p.relative_to(REPO)) for p in found if "__pycache__" not in p.parts]
    paths = (REPO / name for name in listed if name)
    return sorted(p.relative_to(REPO) for p in paths if p.is_file() or p.is_symlink())


def place_of(rel):
    """where the repository file rel (a relative path) goes in a tree, or None"""
    if any(part.startswith(".") for part in rel.parts):
        return None
    for source, place in PLACES:
        if rel == pathlib.Path(source):
            return place and pathlib.Path(place)
        if pathlib.Path(source) in rel.parents:
            return place and pathlib.Path(place) / rel.relative_to(source)
    return None


def install_list():
    """[(repository file, its place in a tree)] of every file the package installs"""
    found = {}
    for source, _ in PLACES:
        for rel in repo_files(source):
            place = place_of(rel)
            if place is not None:
                found[rel] = place
    return sorted(found.items())


def content_of(rel, version):
    data = (REPO / rel).read_bytes()
    if version and rel.suffix == ".rst":
        data = PENDING_TAG.sub(lambda m: m.group(1) + version, data.decode()).encode()
    return data


def install_one(rel, place, tree, version):
    """copy one file; a link into this repository stays a link, to the same file in the tree"""
    source, dest = REPO / rel, tree / place
    resolved = source.resolve()
    if source.is_symlink() and REPO in resolved.parents:
        target = place_of(resolved.relative_to(REPO))
        if target is not None:
            return write_link(dest, os.path.relpath(tree / target, dest.parent))
    return write_file(dest, content_of(rel, version), source.stat().st_mode & 0o777)


def remove_stale(tree, places):
    """remove files of ours that this repository no longer has; the tree's own stay"""
    wanted = {tree / p for p in places}
    ours = [p for f in OWN_FOLDERS if (tree / f).is_dir() for p in (tree / f).rglob("*")]
    for folder in {(tree / p).parent for p in places}:
        ours += [p for p in folder.iterdir() if "csph" in p.name.lower()]
    stale = {p for p in ours if (p.is_file() or p.is_symlink()) and p not in wanted}
    for path in stale:
        path.unlink()
    return len(stale)


def tree_version(tree):
    """the version of a LAMMPS tree the way version markers write it, e.g. 4Jul2026"""
    text = (tree / "src" / "version.h").read_text()
    return re.search(r'LAMMPS_VERSION "([^"]+)"', text).group(1).replace(" ", "")


# --- edits of LAMMPS's own files -------------------------------------------------------------

class LineList:
    """A list in a file, one entry per key line (pattern, group 1 = the key), optionally only
    between the first line matching region_start and the next one matching region_end.  An
    entry runs from its key line up to the next key line, so one of ours can be replaced."""

    def __init__(self, pattern, region_start=None, region_end=None):
        self.pattern = re.compile(pattern)
        self.region = (region_start and re.compile(region_start),
                       region_end and re.compile(region_end))

    def keys(self, lines):
        """[(line index, key)] of the list's entries"""
        start, end = self.region
        inside = start is None
        found = []
        for i, line in enumerate(lines):
            if not inside:
                inside = bool(start.search(line))
                continue
            match = self.pattern.search(line)
            if match:
                found.append((i, match.group(1)))
            if end is not None and end.search(line):
                break
        return found

    def insert(self, text, key, entry, after=None, after_previous=False):
        """text with entry as the list's entry key: before the next key in sorted order, right
        after the previous one (after_previous: in a list whose tail is not sorted), or right
        after the entry named by after (one-line entries)"""
        lines = text.splitlines(keepends=True)
        lines = self.without(lines, key, entry.count("\n"))
        keys = self.keys(lines)
        if after is not None:  # a one-line entry: right after that entry's line
            named = [i for i, k in keys if k == after]
            if not named:
                raise SystemExit(f"install_into: no entry {after} to put {key} after")
            at = named[0] + 1
        elif after_previous:
            at = max((k, i) for i, k in keys if k < key)[1] + 1
        else:
            greater = sorted((k, i) for i, k in keys if k > key)
            if not greater:
                raise SystemExit(f"install_into: no entry sorts after {key}")
            at = greater[0][1]
        return "".join(lines[:at] + [entry] + lines[at:])

    def without(self, lines, key, size):
        """lines without the entry key (up to the next key line, or size lines if none)"""
        keys = self.keys(lines)
        for n, (i, k) in enumerate(keys):
            if k == key:
                end = keys[n + 1][0] if n + 1 < len(keys) else i + size
                return lines[:i] + lines[end:]
        return lines


def add_word(text, statement, word, item=r"(\S+)", after=None):
    """text with word added to the word list of the first match of statement (a regex): after
    the item named by after, else before the first item that sorts after word"""
    match = re.search(statement, text, re.MULTILINE)
    if not match:
        raise SystemExit(f"install_into: no list {statement!r} to add {word} to")
    items = list(re.finditer(item, match.group(0)))
    if word in (m.group(1) for m in items):
        return text
    if after is not None:
        at, new = next(m.end() for m in items if m.group(1) == after), " " + word
    else:
        # an item's text holds its separator: the new one is the first one with word in it
        first = items[0]
        new = (first.group(0)[:first.start(1) - first.start()] + word
               + first.group(0)[first.end(1) - first.start():])
        at = next(m.start() for m in items if m.group(1) > word)
    at += match.start()
    return text[:at] + new + text[at:]


def doc_entry(name, page, description=None, omp=False):
    """a style's line in a Commands_*.rst table, or in a style list if it has a description"""
    if description is not None:
        return f"* :doc:`{name} <{page}>` - {description}\n"
    return f"   * :doc:`{name}{' (o)' if omp else ''} <{page}>`\n"


COMMANDS = LineList(r"^   \* :doc:`([^ `]+)")
STYLES = LineList(r"^\* :doc:`([^ `]+)")
STYLE_TABLE = (("pair", "csph/contact", "pair_csph_contact", False,
                "penalty contact between CSPH bodies and within one"),
               ("pair", "csph/tlsph", "pair_csph_tlsph", True,
                "corrected SPH for solids, total Lagrangian"),
               ("pair", "csph/ulsph", "pair_csph_ulsph", True,
                "corrected SPH for solids, updated Lagrangian"),
               ("fix", "csph/dt", "fix_csph_dt", False,
                "time step of CSPH solids from their wave speeds"),
               ("fix", "csph/integrate", "fix_csph_integrate", True,
                "velocity-Verlet integration of CSPH particles"),
               ("compute", "csph/atom", "compute_csph_atom", False,
                "deformation, stress and energy of CSPH particles"))
STYLE_LIST_FILE = {"pair": "pair_style.rst", "fix": "fix.rst", "compute": "compute.rst"}
PACKAGE_ROW = """   * - :ref:`CSPH <PKG-CSPH>`
     - corrected SPH for solids
     - :doc:`Howto csph <Howto_csph>`
     - ``PACKAGES/csph``
     - sys
"""
ATOM_ROW = """   * - *csph*
     - *atomic* + rmass, vfrac, x0, rho
     - :ref:`CSPH <PKG-CSPH>`
     - corrected SPH solids, see :doc:`atom_style csph <atom_style_csph>`
"""


def style_edits(doc):
    """(file, function of its text) for the style tables and lists"""
    edits = []
    for kind, name, page, omp, description in STYLE_TABLE:
        table = doc / f"Commands_{kind}.rst"
        edits.append((table, lambda t, n=name, e=doc_entry(name, page, omp=omp):
                      COMMANDS.insert(t, n, e)))
        listing = doc / STYLE_LIST_FILE[kind]
        edits.append((listing, lambda t, n=name, e=doc_entry(name, page, description):
                      STYLES.insert(t, n, e)))
    atoms = doc / "atom_style.rst"
    edits.append((atoms, lambda t: LineList(r"^   \* - \*([^*]+)\*$").insert(t, "csph", ATOM_ROW)))
    edits.append((atoms, lambda t: add_word(t, r"^\* style = .*$", "csph", r"\*([a-z/]+)\* or ")))
    return edits


def package_section(version):
    """the package's section of Packages_details.rst: doc/src/Packages_csph.rst"""
    text = content_of(pathlib.Path("doc/src/Packages_csph.rst"), version).decode()
    return text.rstrip("\n") + "\n\n----------\n\n"


def doc_edits(doc, version):
    """(file, function of its text) for every edit of LAMMPS's doc pages"""
    toc = LineList(r"^   (Howto_\w+)$")
    errors = LineList(r"^   (Errors_\w+)$")
    return style_edits(doc) + [
        (doc / "Packages.rst", lambda t: LineList(r"^   \* - :ref:`([A-Z0-9-]+) <").insert(
            t, "CSPH", PACKAGE_ROW)),
        (doc / "Packages_details.rst", lambda t: LineList(r"^   \* :ref:`([A-Z0-9-]+) <").insert(
            t, "CSPH", "   * :ref:`CSPH <PKG-CSPH>`\n")),
        (doc / "Packages_details.rst", lambda t: LineList(r"^\.\. _PKG-([A-Z0-9-]+):$").insert(
            t, "CSPH", package_section(version))),
        (doc / "Howto.rst", lambda t: toc.insert(t, "Howto_csph", "   Howto_csph\n",
                                                 after="Howto_rheo")),
        (doc / "Howto.rst", lambda t: toc.insert(t, "Howto_csph_dispersion",
                                                 "   Howto_csph_dispersion\n",
                                                 after="Howto_csph")),
        (doc / "Errors.rst", lambda t: errors.insert(t, "Errors_csph", "   Errors_csph\n",
                                                     after="Errors_details"))]


DEPEND_BLOCK = 'if (test $1 = "CSPH") then\n  depend OPENMP\nfi\n\n'


def build_edits(tree):
    """(file, function of its text) for the edits of LAMMPS's CMake and make builds"""
    cmake, src = tree / "cmake" / "CMakeLists.txt", tree / "src"
    return [
        (cmake, lambda t: LineList(r"^  ([A-Z0-9-]+)\)?$", r"^set\(STANDARD_PACKAGES",
                                   r"\)").insert(t, "CSPH", "  CSPH\n")),
        # the packages whose module is included before the styles are registered (unsorted):
        # after MACHDYN, which may have downloaded the Eigen3 that CSPH.cmake then uses
        (cmake, lambda t: add_word(t, r"^foreach\(PKG_WITH_INCL GRAPHICS[^)]*\)", "CSPH",
                                   r"([A-Z0-9-]+)", after="MACHDYN")),
        (src / "Makefile", lambda t: LineList(r"^\t([a-z0-9-]+) \\$", r"^PACKAGE = \\$",
                                              r"^$").insert(t, "csph", "\tcsph \\\n",
                                                             after_previous=True)),
        (src / "Makefile", lambda t: add_word(t, r"^PACKLIB = .*$", "csph", r"\s([a-z0-9-]+)")),
        (src / "Makefile", lambda t: add_word(t, r"^PACKSYS = .*$", "csph", r"\s([a-z0-9-]+)")),
        (src / "Depend.sh", lambda t: LineList(r'^if \(test \$1 = "([A-Z0-9-]+)"\) then$').insert(
            t, "CSPH", DEPEND_BLOCK))]


def edit_lammps_files(tree, version):
    """apply every edit of LAMMPS's own files; the number of files changed"""
    edits = build_edits(tree) + doc_edits(tree / "doc" / "src", version)
    texts = {}
    for path, edit in edits:
        texts[path] = edit(texts.get(path, path.read_text()))
    return sum(write_file(path, text.encode(), path.stat().st_mode & 0o777)
               for path, text in texts.items())


def check_tree(tree):
    for part in ("src/version.h", "src/Makefile", "src/Depend.sh", "src/OPENMP/Install.sh",
                 "cmake/CMakeLists.txt", "doc/src/Packages_details.rst"):
        if not (tree / part).is_file():
            raise SystemExit(f"install_into: {tree} is not a LAMMPS source tree (no {part})")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("tree", help="the LAMMPS source tree (with src/, cmake/, doc/)")
    parser.add_argument("--keep-tbd", action="store_true",
                        help="keep the doc pages' '.. versionadded:: TBD' markers")
    args = parser.parse_args()
    tree = pathlib.Path(args.tree).resolve()
    check_tree(tree)
    version = None if args.keep_tbd else tree_version(tree)
    files = install_list()
    written = sum(install_one(rel, place, tree, version) for rel, place in files)
    removed = remove_stale(tree, [place for _, place in files])
    edited = edit_lammps_files(tree, version)
    print(f"CSPH in {tree}: {len(files)} files, {written} written, {removed} removed, "
          f"{edited} LAMMPS files edited")


if __name__ == "__main__":
    sys.exit(main())
