"""The contact scenes of the benchmark suite (pair_style csph/contact; about two minutes): the
colliding rubber rings of examples/rings (TL and UL, their energy balance, overlap and rebound,
and the cost of the contact: the same first 1.3 ms with and without it), the crushed ring of
examples/ring_crush (self contact, TL and UL, and TL without it: the gap between the inner
surfaces), and the symmetric Taylor impact of examples/taylor_bar (two bars meeting head on
against one bar on the rigid wall, at 0.81 mm)."""
import os
import re

import numpy as np

from report import cost, write_table
from runner import Run, example, failure_note, here

COLUMNS = ["scene", "formulation", "resolution", "particles", "steps", "wall_s",
           "us_per_particle_step", "energy_balance", "largest_overlap", "touching_pairs",
           "measure", "against", "rebuilt", "note"]
CRUSH = re.compile(r"energy drift while the plates hold ([-0-9.e+na]+), largest overlap "
                   r"([0-9.]+), touching pairs ([0-9.]+)")
TAYLOR = re.compile(r"final length ([0-9.]+) mm, foot radius ([0-9.]+) mm \(centres\), "
                    r"([0-9.]+) mm \(surface\).*energy balance ([-0-9.e+]+)")
TAYLOR_SPACING = 0.00081


def module(folder, name):
    """an example's analysis script as a module"""
    import importlib.util
    spec = importlib.util.spec_from_file_location(name, example(folder, f"{name}.py"))
    loaded = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(loaded)
    return loaded


def rings_run(label, body, settings="", **variables):
    name = f"rings_{label}"
    args = ["-in", example("rings", "in.rings"), "-var", "out", name, "-var", "body", body,
            "-var", "settings", settings, "-var", "geometry", example("rings", "rings.geometry")]
    for key, value in variables.items():
        args += ["-var", key, str(value)]
    run = Run(name, args)
    run.label = label
    return run


def machdyn_rings_run():
    """MACHDYN's smd/tlsph (hg 10, no artificial viscosity) with smd/hertz on the same rings; a
    Hertz stiffness of 100 E (at E, the rings pass through each other)"""
    run = Run("rings_MACHDYN", ["-in", here("in.machdyn_rings"), "-var", "out", "rings_MACHDYN",
                                "-var", "stiffness", "1.0e9", "-var", "geometry",
                                example("rings", "rings.geometry")])
    run.label = "MACHDYN smd/tlsph hg10 + smd/hertz 100 E"
    return run


def machdyn_rings_row(runner, run):
    history = np.loadtxt(runner.path(f"{run.name}.energy.dat"))
    total = history[:, 5]
    return dict(cost(run, float("nan")), scene="rings", formulation=run.label, resolution="1 mm",
                particles=run.log.get("atoms"),
                energy_balance=np.max(np.abs(total - total[0])) / total[0],
                measure=f"rebound {-history[-1, 6]:.3f} m/s",
                against=f"approach {history[0, 6]:.3f} m/s", note=failure_note(run))


def crush_run(label, body, settings="", self_contact="yes"):
    name = f"crush_{label}"
    run = Run(name, ["-in", example("ring_crush", "in.ring_crush"), "-var", "out", name,
                     "-var", "body", body, "-var", "settings", settings, "-var", "self",
                     self_contact])
    run.label = label
    return run


def taylor_runs(runner):
    bar = runner.body(f"contact_taylor_{TAYLOR_SPACING:g}.data", "--spacing", repr(TAYLOR_SPACING),
                      "--radius", "0.0032", "--length", "0.0324", "--density", "8930",
                      "--layout", "cells", "--clamp-layers", "0")
    pair = f"contact_taylor_two_{TAYLOR_SPACING:g}.data"
    if not os.path.exists(runner.path(pair)):
        runner.shell(["/usr/bin/python3", example("taylor_bar", "two_bars.py"), bar, "0.0324", pair])
    common = ["-in", example("taylor_bar", "in.taylor_bar"), "-var", "spacing",
              repr(TAYLOR_SPACING), "-var", "shared", example("taylor_bar", "taylor_bar.shared")]
    wall = Run("contact_taylor_wall", common + ["-var", "data", bar, "-var", "out",
                                                "contact_taylor_wall"])
    symmetric = Run("contact_taylor_symmetric",
                    common + ["-var", "data", pair, "-var", "symmetric", "yes", "-var", "out",
                              "contact_taylor_symmetric"])
    wall.label, symmetric.label = "TL, one bar on the wall", "TL, two bars head on"
    return wall, symmetric


# the runs of several segments (snapshots) report the cost of their last one only: left out
SEGMENTED = {"steps": "", "wall_s": "", "us_per_particle_step": ""}


def rings_rows(runner, runs):
    plot = module("rings", "plot_rings")
    rows = []
    for run in runs:
        history = np.loadtxt(runner.path(f"{run.name}.energy.dat"))
        total = history[:, 5]
        updates = run.log.get("updates") or {}
        timed = "cost" in run.label
        rows.append(dict(cost(run, float("nan")), scene="rings", formulation=run.label,
                         resolution="1 mm", particles=run.log.get("atoms"),
                         energy_balance=np.max(np.abs(total - total[0])) / total[0],
                         largest_overlap=history[:, 7].max(), touching_pairs=history[:, 6].max(),
                         measure="to 1.3 ms" if timed else f"rebound {-history[-1, 8]:.3f} m/s",
                         against="" if timed else f"approach {history[0, 8]:.3f} m/s",
                         rebuilt=updates.get("rebuilt", ""), note=failure_note(run)))
        if not timed:
            rows[-1].update(SEGMENTED)
    plot.plot_energies([(run.label, np.loadtxt(runner.path(f"{run.name}.energy.dat")))
                        for run in runs[:2]],
                       out=os.path.join(runner.out, "contact_rings_energy.png"))
    return rows


def crush_rows(runner, runs):
    plot = module("ring_crush", "plot_ring_crush")
    rows = []
    for run in runs:
        text = open(runner.path(f"{run.name}.log"), errors="replace").read()
        found = CRUSH.findall(text)
        drift, overlap, touching = (float(v) for v in found[-1]) if found else (np.nan,) * 3
        gap = plot.inner_gap(plot.read_dump(runner.path(f"{run.name}.26.dump")))
        updates = run.log.get("updates") or {}
        rows.append(dict(cost(run, float("nan")), scene="ring crush", formulation=run.label,
                         resolution="1 mm", particles=run.log.get("atoms"),
                         energy_balance=drift, largest_overlap=overlap, touching_pairs=touching,
                         measure=f"inner gap {gap * 1e3:.2f} mm", against="> 0: no crossing",
                         rebuilt=updates.get("rebuilt", ""), note=failure_note(run),
                         **SEGMENTED))
    return rows


def taylor_rows(runner, wall, symmetric):
    def values(run):
        found = TAYLOR.findall(open(runner.path(f"{run.name}.log"), errors="replace").read())
        return tuple(float(v) for v in found[-1]) if found else (np.nan,) * 4
    reference = values(wall)
    rows = []
    for run in (wall, symmetric):
        length, foot, surface, balance = values(run)
        rows.append(dict(cost(run, float("nan")), scene="taylor contact", formulation=run.label,
                         resolution=f"{TAYLOR_SPACING * 1e3:g} mm", particles=run.log.get("atoms"),
                         energy_balance=balance,
                         measure=f"length {length:.3f} mm, foot {surface:.3f} mm",
                         against=f"{(length / reference[0] - 1) * 100:+.2f} %, "
                                 f"{(surface / reference[2] - 1) * 100:+.2f} % of the wall's",
                         note=failure_note(run)))
    return rows


def contact(runner, quick, info):
    rings = [rings_run("TL", "csph/tlsph"), rings_run("UL20", "csph/ulsph", "update 20")]
    costs = [rings_run("TL_cost_contact", "csph/tlsph", tend="1.3e-3"),
             rings_run("TL_cost_none", "csph/tlsph", tend="1.3e-3", contact="no")]
    crush = [crush_run("TL", "csph/tlsph"), crush_run("UL20", "csph/ulsph", "update 20"),
             crush_run("TL_no_self_contact", "csph/tlsph", self_contact="no")]
    wall, symmetric = taylor_runs(runner)
    peers = [] if quick else [machdyn_rings_run()]    # a minute on one core
    runner.execute(rings + crush + [wall, symmetric] + peers)
    runner.execute(costs, jobs=1)    # timed alone
    rows = rings_rows(runner, rings + costs) + [machdyn_rings_row(runner, run) for run in peers]
    rows += crush_rows(runner, crush)
    rows += taylor_rows(runner, wall, symmetric)
    for row in rows:
        for key in COLUMNS:
            row.setdefault(key, "")
    write_table(runner.out, "contact", rows, COLUMNS)
    with_contact, without = (cost(run, float("nan"))["us_per_particle_step"] for run in costs)
    return ["## Contact (pair_style csph/contact; --scenes contact)", "",
            "Colliding rubber rings (examples/rings, 1 mm, to 16 ms): energy balance "
            "max |E(t) - E0| / E0, largest overlap (d - r)/d, rebound speed. The cost of the "
            f"contact over the first 1.3 ms, one run at a time: {with_contact:.4f} against "
            f"{without:.4f} us per particle-step without it, "
            f"{(with_contact / without - 1) * 100:+.1f} %. Crushed ring (examples/ring_crush): "
            "the energy drift while the plates hold (20 to 26 ms) and the smallest gap between "
            "the inner surfaces at 26 ms. Symmetric Taylor impact (examples/taylor_bar, "
            "-var symmetric yes) against the bar on the rigid wall.", "",
            open(os.path.join(runner.out, "contact.md")).read().strip()]
