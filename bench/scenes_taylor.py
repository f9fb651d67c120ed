"""The Taylor bar scene of the benchmark suite (opt-in: --scenes taylor, about an hour on two
cores): the copper bar of examples/taylor_bar on the cells layout. TL runs with the default
hourglass energy (limited to 3 % of the yield stress in the plastic material) at four spacings
and with the quadratic penalty of the elastic bodies (hourglass/yield none) at three. Beside
them: the default UL (the convected form, every stencil rebuilt every 20 steps), and MACHDYN's smd/tlsph and smd/ulsph on the same
particles. It reports final length, foot radius, their errors against the DYNA3D reference,
energy balance and cost. It is not in the default suite: the finest spacing takes half an
hour."""
import os
import re

from report import cost, write_table
from runner import Run, here, example, failure_note

SPACINGS = [0.00081, 0.00054, 0.000405]    # they divide L0 = 32.4 mm
FINEST = 0.000324
# Kamoulakos's benchmark (1990) as the Ansys Technology Showcase (chapter 17, "Impact of a
# metal bar on a rigid wall") gives it: DYNA3D's final length and mushroom radius at 80 us, mm
REFERENCE_LENGTH, REFERENCE_FOOT = 21.66, 7.02
RESULT = re.compile(r"final length ([0-9.]+) mm, foot radius ([0-9.]+) mm \(centres\), "
                    r"([0-9.]+) mm \(surface\).*energy balance ([-0-9.e+]+)")
COLUMNS = ["scene", "formulation", "resolution", "particles", "steps", "wall_s",
           "us_per_particle_step", "length_mm", "length_error", "foot_centres_mm",
           "foot_surface_mm", "foot_error", "energy_balance", "note"]


def taylor_data(runner, spacing, style):
    return runner.body(f"taylor_{spacing:g}_{style}.data", "--spacing", repr(spacing), "--radius",
                       "0.0032", "--length", "0.0324", "--density", "8930", "--layout", "cells",
                       "--clamp-layers", "0", "--style", style)


def taylor_run(runner, label, spacing, pair=None, machdyn=("tlsph", "0.0")):
    """a CSPH run with pair style `pair` (materials.csph is found through LAMMPS_POTENTIALS),
    or without one MACHDYN's smd/<style> with artificial viscosity Q1, machdyn = (style, Q1)"""
    name = f"taylor_{label.replace(' ', '_').replace('=', '')}_{spacing:g}"
    if pair is None:
        args = ["-in", here("in.machdyn_taylor_bar"), "-var", "style", machdyn[0], "-var", "q1",
                machdyn[1], "-var", "data", taylor_data(runner, spacing, "smd")]
    else:
        args = ["-in", example("taylor_bar", "in.taylor_bar"), "-var", "pair", pair, "-var",
                "data", taylor_data(runner, spacing, "csph")]
    run = Run(name, args + ["-var", "spacing", repr(spacing), "-var", "shared",
                            example("taylor_bar", "taylor_bar.shared"), "-var", "out", name])
    run.label, run.spacing = label, spacing
    return run


def measured(log):
    """length, foot radius (centres, surface) and energy balance from a run's last line, or
    nan if it printed none"""
    text = open(log, errors="replace").read() if os.path.exists(log) else ""
    found = RESULT.findall(text)
    return tuple(float(v) for v in found[-1]) if found else (float("nan"),) * 4


def relative(value, reference):
    return (value - reference) / reference


def balance_note(balance):
    """flags a run whose energy does not balance to 1 %"""
    if abs(balance) > 0.01:
        return f"energy balance {balance:.3g}, beyond 1 %"
    return ""


def taylor(runner, quick, info):
    spacings = SPACINGS[:1] if quick else SPACINGS
    runs = [taylor_run(runner, label, h, pair) for h in spacings
            for label, pair in (("TL", "csph/tlsph"),
                                ("TL quadratic penalty", "csph/tlsph hourglass/yield none"))]
    if not quick:    # the finest, for the default only: half an hour on one core
        runs.append(taylor_run(runner, "TL", FINEST, "csph/tlsph"))
    runs += [taylor_run(runner, "UL20", h, "csph/ulsph update 20") for h in spacings]
    runs.append(taylor_run(runner, "MACHDYN tlsph hg10", spacings[0]))
    runs += [taylor_run(runner, f"MACHDYN ulsph Q1={q1}", spacings[0], machdyn=("ulsph", q1))
             for q1 in ("0.0", "1.0")]
    if not quick:
        runs.append(taylor_run(runner, "MACHDYN tlsph hg10", spacings[1]))
    runner.execute(runs)
    rows = []
    for run in runs:
        values = measured(runner.path(f"{run.name}.log"))
        rows.append(dict(cost(run, float("nan")), scene="taylor", formulation=run.label,
                         resolution=f"{run.spacing * 1e3:g} mm", particles=run.log.get("atoms"),
                         length_mm=values[0], length_error=relative(values[0], REFERENCE_LENGTH),
                         foot_centres_mm=values[1], foot_surface_mm=values[2],
                         foot_error=relative(values[2], REFERENCE_FOOT),
                         energy_balance=values[3], note=failure_note(run) or balance_note(values[3])))
    for row in rows:
        for key in COLUMNS:
            row.setdefault(key, "")
    write_table(runner.out, "taylor", rows, COLUMNS)
    return ["## Taylor bar (copper, 227 m/s, 80 µs; --scenes taylor)", "",
            "Cells layout (L0 = 32.4 mm, R0 = 3.2 mm exactly), fix wall/harmonic, J2 plasticity "
            "(yield 0.4 GPa, hardening 0.1 GPa). Length between the end faces, each half a layer "
            "distance beyond its layer of particles; foot radius of the impact face's rim "
            "particle, its centre and its surface estimate (examples/taylor_bar/README.md). "
            f"Errors of the length and of the surface estimate against DYNA3D's {REFERENCE_LENGTH}"
            f" mm and {REFERENCE_FOOT} mm (Kamoulakos's benchmark, as Ansys's Technology Showcase "
            "chapter 17 gives it). Cost on one core, two runs at a time.", "",
            open(os.path.join(runner.out, "taylor.md")).read().strip()]
