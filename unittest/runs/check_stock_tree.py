#!/usr/bin/python3
"""CSPH in a stock LAMMPS tree, built by LAMMPS's own CMake, not by this repository's.

tools/install_into.py puts the package into a fresh copy of the pinned tree (a second run must
change nothing); make yes-csph / yes-openmp / no-csph in a copy of its src/ must place and
remove the package's files and its /omp variants; LAMMPS's cmake/ then configures the tree with
-D PKG_CSPH=on and OPENMP (so that the /omp variants compile too; MPI stubs: one rank is all the
bar needs), builds lmp, which must list the CSPH styles, and runs the bar of
examples/PACKAGES/csph/bar1d with materials.csph from the tree's potentials/, serial and with
-sf omp: the rms error against the analytic solution and the energy change must stay below the
bounds of check_bar1d.py.  The tree and the build are kept in SCRATCH_DIR, so that a rerun
recompiles only what install_into.py wrote anew, through ccache where there is one.
Usage: check_stock_tree.py LAMMPS_SOURCE_DIR SCRATCH_DIR"""
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import time

import lammps_tree
from check_bar1d import ENERGY_BOUND, ERROR_BOUND_N40, bar

# styles that lmp -h of a build with CSPH and OPENMP must list, by kind
STYLES = {"Atom": ("csph",), "Compute": ("csph/atom",),
          "Fix": ("csph/dt", "csph/integrate", "csph/integrate/omp"),
          "Pair": ("csph/tlsph", "csph/tlsph/omp", "csph/ulsph", "csph/ulsph/omp")}
OMP_RUN = ("-sf", "omp", "-pk", "omp", "2")


def timed(label, command, **kwargs):
    """run command, print how long it took; stop the check if it fails"""
    start = time.monotonic()
    run = subprocess.run(command, capture_output=True, text=True, **kwargs)
    print(f"{label}: {time.monotonic() - start:.1f} s", flush=True)
    if run.returncode != 0:
        sys.exit(f"{label} failed (exit {run.returncode}):\n{(run.stdout + run.stderr)[-4000:]}")
    return run.stdout


def configure_options():
    options = ["-G", "Ninja", "-D", "CMAKE_BUILD_TYPE=Release", "-D", "PKG_CSPH=on",
               "-D", "PKG_OPENMP=on", "-D", "BUILD_OMP=on", "-D", "BUILD_MPI=off",
               "-D", "DOWNLOAD_POTENTIALS=off"]
    ccache = shutil.which("ccache")
    if ccache:
        options += ["-D", f"CMAKE_C_COMPILER_LAUNCHER={ccache}",
                    "-D", f"CMAKE_CXX_COMPILER_LAUNCHER={ccache}"]
    return options


def openmp_share(build):
    """compile seconds (summed over jobs) of the OPENMP objects and of all, from .ninja_log"""
    latest = {}
    log = build / ".ninja_log"
    for line in log.read_text().splitlines()[1:] if log.exists() else []:
        start, end, _, output, _ = line.split("\t")
        if output.endswith(".o"):
            latest[output] = (int(end) - int(start)) / 1000.0
    omp = sum(s for o, s in latest.items() if "/OPENMP/" in o)
    return omp, sum(latest.values()), sum("/OPENMP/" in o for o in latest), len(latest)


def build_lmp(tree, build):
    timed("configure with LAMMPS's cmake/", ["cmake", "-S", str(tree / "cmake"), "-B", str(build)]
          + configure_options())
    timed("build lmp", ["cmake", "--build", str(build), "--target", "lmp",
                        "--parallel", str(os.cpu_count() or 2)])
    omp, total, omp_objects, objects = openmp_share(build)
    print(f"compile time of the objects (last build of each, summed over jobs): {total:.0f} s "
          f"for {objects}, of which OPENMP {omp:.0f} s for {omp_objects}")
    return build / "lmp"


def listed_styles(lmp):
    """{kind: set of style names} and the installed packages, from lmp -h"""
    styles, kind, packages = {}, None, set()
    lines = timed("lmp -h", [str(lmp), "-h"]).splitlines()
    for n, line in enumerate(lines):
        heading = re.match(r"\* (\w+) styles", line)
        if heading:
            kind = heading.group(1)
        elif line.startswith("Installed packages"):
            packages = set(lines[n + 2].split())
            kind = None
        elif kind and line and not line.startswith("*"):
            styles.setdefault(kind, set()).update(line.split())
    return styles, packages


def check_styles(lmp):
    styles, packages = listed_styles(lmp)
    failures = [f"lmp -h does not list package {p}" for p in ("CSPH", "OPENMP")
                if p not in packages]
    for kind, names in STYLES.items():
        failures += [f"lmp -h does not list {kind.lower()} style {name}" for name in names
                     if name not in styles.get(kind, set())]
    return failures


def check_bar(lmp, tree):
    """the bar at 40 particles against its analytic solution, serial and with -sf omp"""
    folder = tree / "examples" / "PACKAGES" / "csph" / "bar1d"
    os.environ["LAMMPS_POTENTIALS"] = str(tree / "potentials")  # materials.csph of the tree
    failures = []
    with tempfile.TemporaryDirectory() as scratch:
        for label, options in (("serial", ()), ("-sf omp, 2 threads", OMP_RUN)):
            output = []
            error, drift = bar(str(lmp), str(folder), 40, "csph/tlsph active x", scratch,
                               options, output)
            print(f"bar1d N 40 ({label}): rms error {error:.4f} (bound {ERROR_BOUND_N40}), "
                  f"energy change {drift:+.3e} (bound {ENERGY_BOUND})")
            if not error < ERROR_BOUND_N40:
                failures.append(f"bar1d ({label}): rms error {error} >= {ERROR_BOUND_N40}")
            if not abs(drift) < ENERGY_BOUND:
                failures.append(f"bar1d ({label}): energy change {drift} beyond {ENERGY_BOUND}")
            if options and "csph/tlsph/omp" not in output[0]:
                failures.append("bar1d with -sf omp did not run pair_style csph/tlsph/omp")
    return failures


def make_steps(package, variants):
    """(make target, files that must be in src/ after it, files that must not, whether CSPH is
    installed then)"""
    return (("yes-csph", package, variants, True), ("yes-openmp", package + variants, (), True),
            ("no-csph", ["thr_omp.cpp"], package + variants, False),
            ("yes-csph", package + variants, (), True),  # OPENMP first, then CSPH: Depend.sh
            ("no-openmp", package, variants + ["thr_omp.cpp"], True),
            ("no-csph", (), package, False))


def check_make(tree, scratch):
    """make yes-/no- in a copy of the tree's src/: which files each step puts into src/"""
    src = lammps_tree.real_copy(tree / "src", scratch / "make" / "src")
    package = sorted(p.name for p in (tree / "src" / "CSPH").iterdir()
                     if p.suffix in (".cpp", ".h"))
    variants = sorted(p.name for p in (tree / "src" / "OPENMP").glob("*csph*"))
    failures = []
    for target, present, absent, installed in make_steps(package, variants):
        timed(f"make {target}", ["make", "-C", str(src), target])
        missing = [name for name in present if not (src / name).is_file()]
        left = [name for name in absent if (src / name).exists()]
        failures += [f"after make {target}: {name} is not in src/" for name in missing]
        failures += [f"after make {target}: {name} is still in src/" for name in left]
        settings = (src / "Makefile.package.settings").read_text()
        if installed != ("csph_SYSINC = -I" in settings):
            failures.append(f"after make {target}: the Eigen3 path of Makefile.package.settings "
                            f"is {'missing' if installed else 'still there'}")
    return failures


def main():
    pinned, scratch = (pathlib.Path(p).resolve() for p in sys.argv[1:3])
    tree = lammps_tree.installed_tree(pinned, scratch / "lammps")
    failures = []
    if lammps_tree.install(tree) != (0, 0, 0):
        failures.append("a second run of install_into.py changed the tree")
    failures += check_make(tree, scratch)
    lmp = build_lmp(tree, scratch / "build")
    failures += check_styles(lmp) + check_bar(lmp, tree)
    print("\n".join(failures) if failures else "stock tree: all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
