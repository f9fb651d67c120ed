"""The locking scene (opt-in: --scenes locking, about 40 minutes on two cores): nearly
incompressible and isochoric plastic response against exact answers (issue 27).
- The thick-walled tube of examples/tube, displacement-controlled, J2 without hardening,
  G/k = 100: nu = 0.3, 0.45, 0.49 at 10, 20 and 40 rings across, the inner ring driven
  (nodes layout); the same with a rigid disc's wall half a spacing inside the material
  (cells layout) at nu = 0.49; elastic runs at nu = 0.4999; one run at G/k = 1000 (small
  strain, against Hill's closed form). Reference: the finite-strain radial solution of
  tube_reference.py for the same material.
- Pure bending of the plane-strain J2 beam of examples/bending to its limit moment k H^2 / 2,
  at 10, 20, 40 particles over the height, nu = 0.49 and 0.3, against the closed form.
- Cook's membrane of examples/cook_membrane, neo-Hookean, kappa/mu = 5000 and nu = 0.3, at 8,
  16, 32 and 64 columns, against the mixed finite-element solution of cook_reference.py."""
import importlib.util
import json
import math
import os

from report import cost, write_table
from runner import Run, example, failure_note

TUBE_ACROSS = [10, 20, 40]
TUBE_NU = [0.3, 0.45, 0.49]
COOK_ACROSS = [8, 16, 32, 64]
COOK_FE_GRIDS = [8, 16, 32, 64]
BEND_ACROSS = [10, 20, 40]
COOK_MU = 80.1938e6
# run name: (label, kappa)
COOK_KAPPA = {"5000": ("kappa/mu = 5000", 400889.8e6),
              "nu 0.3": ("nu = 0.3", 2.0 * 80.1938e6 * 1.3 / 1.2)}
TUBE_COLUMNS = ["scene", "formulation", "resolution", "nu", "particles", "steps", "wall_s",
                "collapse", "collapse_vs_reference", "collapse_vs_ln", "expansion",
                "expansion_vs_reference", "expansion_vs_hill", "elastic_vs_reference",
                "energy_balance", "note"]
BEND_COLUMNS = ["scene", "formulation", "resolution", "nu", "particles", "steps", "wall_s",
                "curvature", "moment", "moment_vs_closed_form", "at_twice_elastic_vs_closed_form",
                "energy_balance", "note"]
COOK_COLUMNS = ["scene", "formulation", "resolution", "particles", "steps", "wall_s", "tip_mm",
                "reference_mm", "error", "note"]


def module(folder, name):
    spec = importlib.util.spec_from_file_location(name, example(folder, f"{name}.py"))
    loaded = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(loaded)
    return loaded


def tube_run(runner, n, nu, drive="ring", rigidity=100.0, elastic=False):
    layout = "nodes" if drive == "ring" else "cells"
    data = runner.body(f"tube_{layout}_{n}.data", "--across", str(n), "--layout", layout,
                       generator=("tube", "make_tube.py"))
    name = f"tube_{drive}_{n}_{nu}" + (f"_g{rigidity:g}" if rigidity != 100.0 else "") + \
        ("_elastic" if elastic else "")
    args = ["-in", example("tube", "in.tube"), "-var", "data", data, "-var", "across", str(n),
            "-var", "nu", str(nu), "-var", "drive", drive, "-var", "drive_file",
            example("tube", f"tube_{drive}.drive"), "-var", "rigidity", str(rigidity),
            "-var", "out", name]
    if elastic:    # to 0.4 k/G: elastic at every nu, over 12 periods of the breathing mode
        args += ["-var", "umax", str(0.4 / rigidity), "-var", "load_time", "0.02"]
    else:
        args += ["-var", "umax", str(3.0 / rigidity)]
    run = Run(name, args)
    run.label = {"ring": "inner ring driven", "wall": "rigid disc, wall"}[drive]
    run.label += f", G/k = {rigidity:g}" if rigidity != 100.0 else ""
    run.label += ", elastic" if elastic else ""
    run.resolution, run.nu, run.rigidity, run.elastic = n, nu, rigidity, elastic
    return run


def tube_rows(runner, runs):
    measures = module("tube", "analyse_tube")
    rows = []
    for run in runs:
        s = measures.summary(runner.path(run.name + ".dat"), run.nu, run.rigidity)
        if run.elastic:    # an elastic run has no collapse
            s.update(collapse=math.nan, collapse_vs_reference=math.nan, collapse_vs_ln=math.nan)
        rows.append(dict(cost(run, math.nan), scene="tube", formulation=run.label,
                         resolution=f"{run.resolution} across", nu=run.nu,
                         particles=run.log.get("atoms"), elastic_vs_reference=s["elastic"],
                         energy_balance=s["balance"], note=failure_note(run),
                         **{key: s[key] for key in ("collapse", "collapse_vs_reference",
                                                    "collapse_vs_ln", "expansion",
                                                    "expansion_vs_reference",
                                                    "expansion_vs_hill")}))
    return rows, measures


def tube(runner, quick):
    sizes = TUBE_ACROSS[:2] if quick else TUBE_ACROSS
    runs = [tube_run(runner, n, nu) for n in reversed(sizes) for nu in TUBE_NU]
    runs += [tube_run(runner, n, 0.49, drive="wall") for n in reversed(sizes)]
    runs += [tube_run(runner, n, 0.4999, drive=drive, elastic=True)
             for n in sizes[:1 if quick else 2] for drive in ("ring", "wall")]
    runs += [tube_run(runner, sizes[1], nu, rigidity=1000.0) for nu in (0.3, 0.49)]
    runner.execute(runs)
    rows, measures = tube_rows(runner, runs)
    write_table(runner.out, "locking_tube", rows, TUBE_COLUMNS)
    curves = [(f"{run.label}, {run.resolution} across, nu = {run.nu}",
               runner.path(run.name + ".dat"), run.nu, run.rigidity) for run in runs
              if not run.elastic and run.rigidity == 100.0 and run.resolution == sizes[0]]
    measures.plot(os.path.join(runner.out, "locking_tube"), curves)
    return rows


def cook_reference(runner, mu, kappa, quick):
    """the top corner's displacement of the mixed FE solution per grid, cached in the work
    folder (four grids take about five minutes)"""
    grids = COOK_FE_GRIDS[:3] if quick else COOK_FE_GRIDS
    cache = runner.path(f"cook_fe_{kappa / mu:.6g}.json")
    if os.path.exists(cache):
        with open(cache) as f:
            done = json.load(f)
        if [int(g) for g in done] == grids:
            return {int(g): v for g, v in done.items()}
    fe = module("cook_membrane", "cook_reference")
    tips = {n: fe.Cook(n, mu * 1e-6, kappa * 1e-6).solve(100.0) for n in grids}
    with open(cache, "w") as f:
        json.dump(tips, f)
    return tips


def extrapolate(tips):
    """Richardson's extrapolation of the three finest grids (grid ratio 2), and its order"""
    grids = sorted(tips)[-3:]
    a, b, c = (tips[g] for g in grids)
    ratio = (b - a) / (c - b)
    order = math.log2(ratio) if ratio > 1.0 else float("nan")
    return c + (c - b) / (ratio - 1.0) if ratio > 1.0 else c, order


def cook_run(runner, n, name_part, label, kappa):
    data = runner.body(f"cook_{n}.data", "--across", str(n),
                       generator=("cook_membrane", "make_cook.py"))
    name = f"cook_{n}_{name_part.replace(' ', '_')}"
    run = Run(name, ["-in", example("cook_membrane", "in.cook"), "-var", "data", data, "-var",
                     "across", str(n), "-var", "kappa", repr(kappa), "-var", "out", name])
    run.label, run.resolution = f"CSPH TL, {label}", n
    return run


def cook(runner, quick):
    sizes = COOK_ACROSS[:3] if quick else COOK_ACROSS
    runs = {part: [cook_run(runner, n, part, label, kappa) for n in reversed(sizes)]
            for part, (label, kappa) in COOK_KAPPA.items()}
    runner.execute([run for group in runs.values() for run in group])
    rows, notes = [], []
    for part, (label, kappa) in COOK_KAPPA.items():
        tips = cook_reference(runner, COOK_MU, kappa, quick)
        reference, order = extrapolate(tips)
        notes.append(f"- {label}: mixed FE (Taylor-Hood) top-corner "
                     "displacement " + ", ".join(f"{tips[g]:.4f}" for g in sorted(tips)) +
                     f" mm on {', '.join(str(g) for g in sorted(tips))} grids; Richardson "
                     f"{reference:.4f} mm (order {order:.2f})")
        for run in sorted(runs[part], key=lambda r: r.resolution):
            tip = tip_of(runner, run)
            rows.append(dict(cost(run, float("nan")), scene="cook", formulation=run.label,
                             resolution=f"{run.resolution} columns",
                             particles=run.log.get("atoms"), tip_mm=tip,
                             reference_mm=reference, error=tip / reference - 1.0,
                             note=failure_note(run)))
    write_table(runner.out, "locking_cook", rows, COOK_COLUMNS)
    return rows, notes


def tip_of(runner, run):
    """the last row's top-corner displacement in <out>.dat"""
    try:
        with open(runner.path(run.name + ".dat")) as f:
            rows = [line.split() for line in f if not line.startswith("#")]
        return float(rows[-1][2])
    except (OSError, IndexError, ValueError):
        return float("nan")


def bending_run(runner, n, nu):
    data = runner.body(f"beam_{n}.data", "--across", str(n), generator=("bending", "make_beam.py"))
    name = f"bending_{n}_{nu}"
    run = Run(name, ["-in", example("bending", "in.bending"), "-var", "data", data, "-var",
                     "across", str(n), "-var", "nu", str(nu), "-var", "out", name])
    run.resolution, run.nu = n, nu
    return run


def bending(runner, quick):
    sizes = BEND_ACROSS[:2] if quick else BEND_ACROSS
    runs = [bending_run(runner, n, 0.49) for n in reversed(sizes)]
    runs += [bending_run(runner, n, 0.3) for n in sizes[:2]]
    runner.execute(runs)
    measures = module("bending", "analyse_bending")
    rows = []
    for run in runs:
        s = measures.summary(runner.path(run.name + ".dat"), run.nu)
        rows.append(dict(cost(run, float("nan")), scene="bending", formulation="CSPH TL",
                         resolution=f"{run.resolution} across", nu=run.nu,
                         particles=run.log.get("atoms"), curvature=s["curvature"],
                         moment=s["moment"], moment_vs_closed_form=s["moment_vs_closed_form"],
                         at_twice_elastic_vs_closed_form=s["twice_elastic"],
                         energy_balance=s["balance"],
                         note=failure_note(run)))
    write_table(runner.out, "locking_bending", rows, BEND_COLUMNS)
    return rows


def locking(runner, quick, info):
    tube(runner, quick)
    bending(runner, quick)
    _, notes = cook(runner, quick)
    return ["## Locking: thick-walled tube, pure bending, Cook's membrane (--scenes locking)", "",
            "Tube (examples/tube): J2 without hardening, G/k = 100, displacement-controlled to "
            "u_a/a = 0.03. collapse = the largest p/k, against the finite-strain radial "
            "reference of the same material (tube_reference.py) and against the small-strain "
            "2 ln(b/a) = 1.3863; expansion = u_a/a where p first reaches 1.3 k, against the "
            "reference and against Hill's small-strain incompressible closed form; elastic = "
            "the slope of p against u_a/a over 0.1 to 0.4 k/G against the reference's; "
            "energy balance = (kinetic + potential + plastic work - work of the drive) / work. "
            "locking_tube.png: p against u_a/a at the coarsest spacing.", "",
            open(os.path.join(runner.out, "locking_tube.md")).read().strip(), "",
            "Pure bending (examples/bending): plane-strain J2 beam 4 H long, G/k = 1000, ends "
            "rotated as smooth platens to kappa H = 0.03 (30 times the elastic limit); moment = "
            "M / M_p at the end, M_p = k H^2 / 2, against the small-strain closed form "
            "1 - (kappa_e / kappa)^2 / 3, also at 2 kappa_e (11/12 M_p).", "",
            open(os.path.join(runner.out, "locking_bending.md")).read().strip(), "",
            "Cook's membrane (examples/cook_membrane): plane strain, neo-Hookean, mu = 80.1938 "
            "MPa, resultant 100 N/mm, damped to rest; tip = vertical displacement of the top "
            "corner; reference = the extrapolated mixed FE solution (cook_reference.py).", "",
            *notes, "", open(os.path.join(runner.out, "locking_cook.md")).read().strip()]
