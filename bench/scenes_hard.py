"""The hard cases of the benchmark suite: runs that stress a formulation (updates every step,
large amplitude, perturbed particles, nu = 0.499, coarse bodies, a twisting column, free
rotation), each with pass/fail checks. See doc/benchmarks.md for what the numbers mean."""
import math
import os

import numpy as np

import csph_metrics as metrics
from runner import Run, here, example, failure_note
from scenes_common import (ETA_1D, ETA_3D, FORMULATIONS, EVERY_STENCIL, formulations, bar_run,
                           bar_measure, cylinder_run, tip_error, energy_and_mode,
                           cylinder_measure)


def verdict(checks):
    """checks: (description, measured, bound, passes); a bound of None is a yes/no check"""
    def show(description, measured, bound, passes):
        if bound is None:
            return f"{description}: {'yes' if passes else 'no'}"
        if isinstance(measured, float) and math.isnan(measured):
            return f"{description}: not measured"
        return f"{description} {measured:.3g} {'<=' if passes else '>'} {bound:g}"
    return all(c[3] for c in checks), "; ".join(show(*c) for c in checks)


def standard_checks(run, energy, mode=None, energy_bound=0.01, mode_bound=0.1):
    checks = [("completes", None, None, run.rc == 0),
              ("energy drift", energy, energy_bound, energy <= energy_bound)]
    if mode is not None:
        checks.append(("mean mode indicator", mode, mode_bound, mode <= mode_bound))
    return checks


def bar_cases(quick):
    """reference updates every step on the bar, and the bar at v0/c = 0.05"""
    periods = 5 if quick else 20
    reference = bar_run("TL0", 40, periods=periods, pair="csph/tlsph hourglass 0", tag="_long")
    every = [bar_run(label, 40, periods=periods, pair=pair, tag="_long") for label, pair in
             (("UL1", "csph/ulsph update 1"),
              ("DUL1 d0", "csph/ulsph update 1 gradient direct distortion 0"),
              ("PUL1", "csph/ulsph update 1 gradient incremental hourglass 0"),
              ("PSUL1", f"csph/ulsph update 1 gradient incremental eta {ETA_1D}"))]

    def update_every_step(run):
        error, energy = bar_measure(run)
        tl_error = bar_measure(reference)[0]
        return standard_checks(run, energy) + [
            ("error / TL0 error", error / tl_error, 1.5, error <= 1.5 * tl_error)]
    large = [bar_run(label, 40, v0=25.0, pair=pair, tag="_v25")
             for label, pair in formulations(ETA_1D) if label in ("TL", "UL3", "PUL3", "PSUL3")]

    def large_amplitude(run):
        error, energy = bar_measure(run)
        return standard_checks(run, energy) + [("rms error", error, 0.2, error <= 0.2)]
    return [reference] + every + large, \
        [(f"bar, update every step, {periods} periods", r, update_every_step) for r in every] + \
        [("bar at v0/c = 0.05", r, large_amplitude) for r in large]


def cylinder_cases(runner, quick):
    """update every step at small amplitude, perturbed particles, nu = 0.499, a coarse body,
    and the paper's amplitude over 4.5 s with updates every 3 steps"""
    runs, cases = [], []
    for more_runs, more_cases in (every_step_cases(runner, quick), perturbed_cases(runner, quick),
                                  stiff_and_coarse_cases(runner, quick),
                                  paper_amplitude_cases(runner), cylinder_against_tl(runner)):
        runs += more_runs
        cases += more_cases
    return runs, cases


def every_step_cases(runner, quick):
    """the cylinder at 0.188 m/s with updates every step, against TL0"""
    # the paper's eta form runs 4 times shorter steps (fix csph/dt, eta 1): 2 s of it, half a
    # period, is enough
    duration = 2.0 if quick else 11.6
    every_ref = cylinder_run(runner, "TL0", 0.081, 0.188, duration, pair="csph/tlsph hourglass 0",
                             tag="_update1")
    every = [cylinder_run(runner, "UL1", 0.081, 0.188, duration, pair="csph/ulsph update 1",
                          tag="_update1"),
             cylinder_run(runner, "DUL1 d0", 0.081, 0.188, duration,
                          pair="csph/ulsph update 1 gradient direct distortion 0", tag="_update1"),
             cylinder_run(runner, "PSUL1", 0.081, 0.188, 2.0,
                          pair=f"csph/ulsph update 1 gradient incremental eta {ETA_3D}",
                          tag="_update1")]

    def every_step(run):
        error, energy, mode = cylinder_measure(run, every_ref)
        return standard_checks(run, energy, mode) + [("tip error vs TL0", error, 0.1,
                                                      error <= 0.1)]
    return [every_ref] + every, \
        [(f"cylinder 0.188 m/s, update every step, "
          f"{2.0 if r.label.startswith('PSUL') else duration} s", r, every_step) for r in every]


def perturbed_cases(runner, quick):
    """particles perturbed by 20 % of the spacing, against a finer TL0 run, bound by twice the
    regular lattice's error"""
    fine = 0.0648 if quick else 0.0405
    reference = cylinder_run(runner, "TL0", fine, 0.188, 2.0, pair="csph/tlsph hourglass 0",
                             tag="_small_strain")
    regular = cylinder_run(runner, "TL0", 0.081, 0.188, 2.0, pair="csph/tlsph hourglass 0",
                           tag="_small_strain")
    perturbed = [cylinder_run(runner, label, 0.081, 0.188, 2.0, pair=pair, tag="_perturbed",
                              perturb=0.2)
                 for label, pair in FORMULATIONS if label in ("TL0", "TL", "UL3", "PSUL3")]

    def irregular(run):
        error, energy, mode = cylinder_measure(run, reference)
        bound = 2.0 * tip_error(regular, reference)
        return standard_checks(run, energy) + [
            (f"tip error vs h = {fine} TL0 (bound: twice the regular lattice's)", error, bound,
             error <= bound)]
    return [reference, regular] + perturbed, \
        [("cylinder 0.188 m/s, particles perturbed by 20 % h", r, irregular) for r in perturbed]


def stiff_and_coarse_cases(runner, quick):
    """nearly incompressible rubber (nu = 0.499, not in --quick) and 4 particles across the
    radius: stable, without zero-energy modes"""
    incompressible = "neohookean mu 333555.7038 kappa 166666666.7"
    stiff = [] if quick else [
        cylinder_run(runner, label, 0.081, 0.188, 1.0, pair=pair, tag="_nu0.499",
                     material=incompressible)
        for label, pair in FORMULATIONS if label in ("TL", "UL3")]
    coarse = [cylinder_run(runner, label, 0.32 / 3.0, 1.88, 2.0 if quick else 4.0, pair=pair,
                           tag="_coarse")
              for label, pair in FORMULATIONS if label in ("TL", "UL3", "PSUL3", "PSUL20")]
    cases = [("cylinder 0.188 m/s, nu = 0.499, 1 s", r, stable_without_modes) for r in stiff]
    cases += [("cylinder 1.88 m/s, 4 particles across the radius", r, stable_without_modes)
              for r in coarse]
    return stiff + coarse, cases


def paper_amplitude_cases(runner):
    """the paper's amplitude (1.88 m/s) over 4.5 s, updates every 3 steps, against TL0"""
    large_ref = cylinder_run(runner, "TL0", 0.081, 1.88, 4.5, pair="csph/tlsph hourglass 0",
                             tag="_large")
    large = [cylinder_run(runner, label, 0.081, 1.88, 4.5, pair=pair, tag="_large")
             for label, pair in FORMULATIONS if label in ("TL", "UL3", "PSUL3")]

    def paper_amplitude(run):
        error, energy, mode = cylinder_measure(run, large_ref)
        out_of_plane = float(np.max(np.abs(run.column("v_uy")))) if run.series else math.nan
        amplitude = float(np.max(np.abs(large_ref.column("v_ux"))))
        return standard_checks(run, energy) + [
            ("tip error vs TL0", error, 0.05, error <= 0.05),
            ("out-of-plane tip / amplitude", out_of_plane / amplitude, 1e-6,
             out_of_plane <= 1e-6 * amplitude)]
    return [large_ref] + large, \
        [("cylinder 1.88 m/s, 4.5 s (update 3 for UL)", r, paper_amplitude) for r in large]


def cylinder_against_tl(runner):
    """every stencil rebuilt every 3 steps at the paper's amplitude, against TL with its
    hourglass energy: the convected form's tip within 0.05 of the amplitude"""
    reference = cylinder_run(runner, "TL", 0.081, 1.88, 4.5, pair="csph/tlsph", tag="_large")
    runs = [cylinder_run(runner, label, 0.081, 1.88, 4.5, pair=pair, tag="_large")
            for label, pair in EVERY_STENCIL if label == "UL3"]

    def against_tl(run):
        error, energy, mode = cylinder_measure(run, reference)
        return standard_checks(run, energy, energy_bound=0.005) + [
            ("tip error vs TL", error, 0.05, error <= 0.05)]
    return [reference] + runs, [("cylinder 1.88 m/s, 4.5 s, against TL", r, against_tl)
                                for r in runs]


def stable_without_modes(run):
    return standard_checks(run, *energy_and_mode(run))


def plate_cases(quick):
    """the oscillating plate (dx = H/10) over 5 periods"""
    periods = 1 if quick else 5
    styles = [("TL0", "csph/tlsph hourglass 0"), ("TL", "csph/tlsph"),
              ("UL1", "csph/ulsph update 1"), ("UL3", "csph/ulsph update 3"),
              ("UL20", "csph/ulsph update 20"),
              ("DUL20 d0.05", "csph/ulsph update 20 gradient direct distortion 0.05"),
              ("PSUL3", f"csph/ulsph update 3 gradient incremental eta {ETA_3D}")]
    runs = []
    for label, pair in styles:
        # the paper's eta form fails within one period, at a 4 times shorter step
        length = 1 if label.startswith("PSUL") else periods
        run = Run(f"plate_{label.replace(' ', '_')}",
                  ["-in", example("plate2d", "in.plate2d"), "-var", "geometry",
                   example("plate2d", "plate2d.geometry"), "-var", "pair", pair, "-var",
                   "periods", str(length), "-var", "out", f"plate_{label.replace(' ', '_')}"])
        run.series_file = f"{run.name}.tip.dat"
        run.label = label
        runs.append(run)
    reference = runs[0]

    def measures(run):
        t, uy = run.column("v_t"), run.column("v_uy")
        return metrics.period(t, uy), metrics.amplitude_ratio(t, uy)

    def oscillates(run):
        period, ratio = measures(run) if run.rc == 0 else (math.nan, math.nan)
        tl_period = measures(reference)[0]
        change = abs(period / tl_period - 1.0)
        energy = metrics.drift(run.column("v_etotal"))
        if run.label.startswith("UL"):    # every stencil rebuilt: against TL, tighter
            change = abs(period / measures(runs[1])[0] - 1.0)
            return standard_checks(run, energy, energy_bound=0.005) + [
                ("period vs TL", change, 0.01, change <= 0.01),
                ("1 - last/first amplitude", 1.0 - ratio, 0.03, ratio > 0.97)]
        return standard_checks(run, energy) + [
            ("period vs TL0", change, 0.02, change <= 0.02),
            ("1 - last/first amplitude", 1.0 - ratio, 0.03, ratio > 0.97)]
    return runs, [(f"plate dx = H/10, {1 if r.label.startswith('PSUL') else periods} periods", r,
                   oscillates) for r in runs[1:]]


def column_cases(runner, quick):
    """the twisting column (SPHinXsys), h = 1/6 and 1/10, to 0.5 s"""
    runs, cases = [], []
    for h in (1.0 / 6.0,) if quick else (1.0 / 6.0, 0.1):
        data = f"column_h{h:.4f}.data"
        runner.shell(["/usr/bin/python3", example("column", "make_column.py"), "--spacing",
                      repr(h), data])
        for label, pair in [("TL0", "csph/tlsph hourglass 0"), ("TL", "csph/tlsph")] + EVERY_STENCIL:
            run = Run(f"column_{label}_h{h:.4f}",
                      ["-in", example("cylinder", "in.cylinder"), "-var", "shared",
                       example("cylinder", "bending.shared"), "-var", "data", data,
                       "-var", "spacing", repr(h), "-var", "material",
                       f"file {example('column', 'materials.csph')} column_rubber",
                       "-var", "vx", "0.0", "-var", "omega", "100.0", "-var", "height", "6.0",
                       "-var", "tend", "0.5", "-var", "pair", pair, "-var", "out",
                       f"column_{label}_h{h:.4f}"])
            run.series_file = f"{run.name}.tip.dat"
            run.label = label
            runs.append(run)
            cases.append((f"twisting column, h = {h:.4g}, 0.5 s", run, twisted))
    return runs, cases


def twisted(run):
    energy, mode = energy_and_mode(run)
    largest = float(np.max(run.column("c_mode_max"))) if run.series else math.nan
    return standard_checks(run, energy, mode, energy_bound=0.005, mode_bound=0.05) + [
        ("max mode indicator", largest, 0.5, largest <= 0.5)]


def spin_cases():
    """a freely spinning square, one turn"""
    runs = []
    for label, pair in (("TL", "csph/tlsph"), ("UL3", "csph/ulsph update 3"),
                        ("DUL3 d0", "csph/ulsph update 3 gradient direct distortion 0"),
                        ("PSUL3", f"csph/ulsph update 3 gradient incremental eta {ETA_3D}"),
                        ("PSUL3 local", f"csph/ulsph update 3 gradient incremental eta "
                                        f"{ETA_3D} hframe local")):
        run = Run(f"spin_{label.replace(' ', '_')}",
                  ["-in", here("in.spin2d"), "-var", "pair", pair, "-var", "out",
                   f"spin_{label.replace(' ', '_')}"])
        run.series_file = f"{run.name}.tip.dat"
        run.label = label
        runs.append(run)
    return runs, [("free rotation, one turn", r, stable_without_modes) for r in runs]


def rebuilds(run):
    """what the updates of a csph/ulsph run rebuilt, from its log"""
    counts = run.log.get("updates")
    if not counts:
        return ""
    text = f"; {counts['updates']} updates, {counts['rebuilt']} rows rebuilt"
    if "gradient" not in " ".join(run.args):    # the default, convected form
        text += (f" ({counts['renewed']} with renewed weights, partners: {counts['joined']} "
                 f"joined, {counts['left']} left)")
    return text


def hard_cases(runner, quick, info):
    runs, cases = bar_cases(quick)
    for more_runs, more_cases in (cylinder_cases(runner, quick), plate_cases(quick),
                                  column_cases(runner, quick), spin_cases()):
        runs += more_runs
        cases += more_cases
    if quick:
        # the paper's forms are references that fail; in 2-D and 3-D they cost minutes (their
        # step is 4 times shorter), more than --quick has
        def costly(run):
            return run.label.startswith(("PUL", "PSUL")) and not run.name.startswith("bar")
        runs = [run for run in runs if not costly(run)]
        cases = [case for case in cases if not costly(case[1])]
    runner.execute(runs)
    lines = ["## Hard cases", "",
             "Each case passes when every check holds. Energy drift = max |E - E0|/E0; mean "
             "mode indicator = largest over time of the particle mean of compute csph/atom "
             "hourglass (the part of the partner offsets that the mean F of each pair does "
             "not explain). TL0: total Lagrangian without hourglass control; TL, UL: the "
             "defaults (UL: the convected form, every stencil rebuilt at every update); DUL: "
             "the direct form (d0: every stencil rebuilt at every update); PUL, PSUL: the "
             "paper's incremental forms.", "",
             "| case | formulation | verdict | checks |", "|---|---|---|---|"]
    csv = ["case,formulation,pass,checks,note"]
    for case, run, checks in cases:
        passed, detail = verdict(checks(run))
        detail += rebuilds(run)
        note = failure_note(run)
        label = getattr(run, "label", run.name.split("_", 1)[1])
        lines.append(f"| {case} | {label} | {'PASS' if passed else 'FAIL'} | {detail}"
                     f"{'; ' + note if note else ''} |")
        csv.append(f"\"{case}\",{label},{int(passed)},\"{detail}\",\"{note}\"")
        print(f"HARD {case} [{label}]: {'PASS' if passed else 'FAIL'} ({detail})", flush=True)
    with open(os.path.join(runner.out, "hard.csv"), "w") as out:
        out.write("\n".join(csv) + "\n")
    with open(os.path.join(runner.out, "hard.md"), "w") as out:
        out.write("\n".join(lines[2:]) + "\n")
    return lines
