"""The scenes of the benchmark suite: what each runs, how its error is measured, and the
tables and plots it writes. See doc/benchmarks.md for what the numbers mean."""
import math
import os

import numpy as np

import csph_metrics as metrics
import scenes_convergence as convergence_scenes
import scenes_taylor
from report import cost, write_table, plot_error_cost
from runner import Run, here, example, failure_note

ALL = ["bar", "plate", "cantilever", "cylinder", "hard", "performance"]
OPTIONAL = ["taylor"]    # not run by default: minutes per run at its finest spacing

# The paper's stabilisation parameter: 0.3 in 1-D; in 3-D, where the lattice symbol of the
# stabilised gradient with h = (R/2)(1,1,1) is about 3.5 times weaker (method.md, Appendix A),
# 1.0 (pair_csph_ulsph.rst, "Choosing eta in 3d")
ETA_1D, ETA_3D = 0.3, 1.0


def formulations(eta):
    """CSPH formulations: (label, pair style); the 1-D bar adds "active x". TL0 is the total
    Lagrangian form without hourglass control, TL and UL the package defaults (hourglass 0.25,
    direct updated Lagrangian), PUL and PSUL the paper's incremental forms"""
    return [("TL0", "csph/tlsph hourglass 0"), ("TL", "csph/tlsph"),
            ("UL3", "csph/ulsph update 3"), ("UL20", "csph/ulsph update 20"),
            ("PUL3", "csph/ulsph update 3 gradient incremental hourglass 0"),
            ("PUL20", "csph/ulsph update 20 gradient incremental hourglass 0"),
            ("PSUL3", f"csph/ulsph update 3 gradient incremental eta {eta}"),
            ("PSUL20", f"csph/ulsph update 20 gradient incremental eta {eta}")]


FORMULATIONS = formulations(ETA_3D)
# the 3-D scenes leave out the paper's standard form, which fails there (hard cases, bar), and
# run its eta form only where it is affordable: fix csph/dt gives it a 4 eta times smaller
# step (its 1-D zig-zag frequency), 4 times at eta = 1
CYLINDER_FORMS = [f for f in FORMULATIONS if f[0] in ("TL0", "TL", "UL3", "UL20", "PSUL3")]
# the performance scene adds the updates that rebuild every row (distortion 0), so that the
# cost of a rebuild shows, and the paper's standard form
PERFORMANCE_FORMS = CYLINDER_FORMS + [
    ("UL3 d0", "csph/ulsph update 3 distortion 0"), ("UL20 d0", "csph/ulsph update 20 distortion 0"),
    ("PUL3", dict(FORMULATIONS)["PUL3"]), ("PUL20", dict(FORMULATIONS)["PUL20"]),
    ("PSUL20", dict(FORMULATIONS)["PSUL20"])]
MACHDYN = [("MACHDYN hg0", 0.0), ("MACHDYN hg10", 10.0)]

# bar parameter set A: L = 1 m, c = 500 m/s, v0 = 5 m/s
BAR_C, BAR_L = 500.0, 1.0
# names of the time-series columns (fix ave/time of the inputs)
TIP = ["v_ux", "v_uy", "v_uz"]
COLUMNS = ["scene", "formulation", "resolution", "particles", "steps", "ranks", "wall_s",
           "wall_per_sim_s", "us_per_particle_step", "pair_us_per_particle_step", "error",
           "energy_drift", "mode_ave_max", "peak_rss_mb", "note"]


def run_scene(name, runner, quick, info):
    return {"bar": bar, "plate": convergence_scenes.plate,
            "cantilever": convergence_scenes.cantilever, "cylinder": convergence_scenes.cylinder,
            "hard": hard_cases, "performance": performance,
            "taylor": scenes_taylor.taylor}[name](runner, quick, info)


# ---------------------------------------------------------------- 1-D bar


def bar_run(label, n, v0=5.0, periods=2, pair=None, hg=None, tag=""):
    name = f"bar_{label.replace(' ', '_')}_N{n}{tag}"
    if hg is None:
        style, _, options = pair.partition(" ")
        args = ["-in", example("bar1d", "in.bar1d"), "-var", "N", str(n), "-var", "pair",
                f"{style} active x {options}".strip(),
                "-var", "v0", str(v0), "-var", "periods", str(periods), "-var", "materials",
                example("bar1d", "materials.csph")]
    else:
        args = ["-in", here("in.machdyn_bar1d"), "-var", "N", str(n), "-var", "hg", str(hg),
                "-var", "v0", str(v0), "-var", "periods", str(periods)]
    run = Run(name, args + ["-var", "out", f"{name}.dat"])
    run.series_file = f"{name}.dat"
    run.label, run.resolution, run.v0 = label, n, v0
    return run


def bar_measure(run):
    """rms(u_B - exact)/u_max over the run and max |E - E0|/E0 (series: step t uB uexact vB
    vexact etotal)"""
    rows = np.array(run.series) if run.series else np.zeros((0, 7))
    umax = run.v0 * BAR_L / (4.0 * BAR_C)
    error = math.nan
    if run.rc == 0 and len(rows):
        error = metrics.rms_relative(run.column("v_uB"), run.column("v_uexact"), umax)
    return error, metrics.drift(run.column("v_etotal"))


def bar(runner, quick, info):
    sizes = [40, 80] if quick else [40, 80, 160, 320]
    runs = [bar_run(label, n, pair=pair) for n in sizes for label, pair in formulations(ETA_1D)]
    runs += [bar_run(label, n, hg=hg) for n in sizes for label, hg in MACHDYN]
    runner.execute(runs)
    rows = []
    for run in runs:
        error, energy = bar_measure(run)
        rows.append(dict(cost(run, run.series[-1][1] if run.series else math.nan),
                         scene="bar", formulation=run.label, resolution=f"N={run.resolution}",
                         particles=run.resolution, error=error, energy_drift=energy,
                         note=failure_note(run)))
    text = ["## 1-D bar (parameter set A, 2 periods)", "",
            "error = rms(u_B - exact)/u_max against the analytic solution; energy drift = "
            f"max |E - E0|/E0; cost on one core (two runs at a time). PSUL: eta = {ETA_1D}."]
    return text + finish_scene(runner, "bar", rows, "1-D bar: error against cost")


# ---------------------------------------------------------------- cylinder


def cylinder_data(runner, spacing, style="csph", perturb=0.0):
    name = f"cyl_{spacing:g}{'_p%g' % perturb if perturb else ''}_{style}.data"
    perturbation = ["--perturb", str(perturb), "--seed", "7"] if perturb else []
    return runner.body(name, "--spacing", str(spacing), "--style", style, *perturbation)


def cylinder_run(runner, label, spacing, vx, tend, pair=None, hg=None, tag="", perturb=0.0,
                 material=None, steps=0):
    name = f"cyl{tag}_{label.replace(' ', '_')}_h{spacing:g}"
    if hg is None:
        args = ["-in", example("cylinder", "in.cylinder"), "-var", "pair", pair,
                "-var", "shared", example("cylinder", "bending.shared")]
        if material:
            args += ["-var", "material", material]
    else:
        args = ["-in", here("in.machdyn_cylinder"), "-var", "hg", str(hg), "-var", "shared",
                example("cylinder", "bending.shared")]
    style = "csph" if hg is None else "smd"
    args += ["-var", "data", cylinder_data(runner, spacing, style, perturb), "-var", "spacing",
             str(spacing), "-var", "vx", str(vx), "-var", "tend", str(tend), "-var", "steps",
             str(steps), "-var", "out", name]
    run = Run(name, args)
    run.series_file = f"{name}.tip.dat"
    run.label, run.resolution = label, spacing
    return run


def tip_history(run):
    return run.column("v_t"), np.column_stack([run.column(c) for c in TIP]) \
        if run.series else np.zeros((0, 3))


def tip_error(run, reference):
    """rms over time of |u_tip - u_ref| / max |u_ref| (csph_metrics.tip_error)"""
    if run.rc != 0 or not run.series:
        return math.nan
    return metrics.tip_error(*tip_history(run), *tip_history(reference))


def energy_and_mode(run):
    """energy drift and the largest mean zero-energy-mode indicator (CSPH runs) of a run"""
    mode = run.column("c_mode_ave")
    return metrics.drift(run.column("v_etotal")), float(np.max(mode)) if len(mode) else math.nan


def cylinder_measure(run, reference):
    return (tip_error(run, reference),) + energy_and_mode(run)


def finish_scene(runner, scene, rows, title):
    for row in rows:
        for key in COLUMNS:
            row.setdefault(key, "")
    write_table(runner.out, scene, rows, COLUMNS)
    plot_error_cost(runner.out, scene, rows, title)
    return ["", f"![{scene}]({scene}.png)", "", open(os.path.join(runner.out, f"{scene}.md"))
            .read().strip()]


# ---------------------------------------------------------------- hard cases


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
             (("UL1", "csph/ulsph update 1"), ("UL1 d0", "csph/ulsph update 1 distortion 0"),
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
    cases, runs = [], []
    # the paper's eta form runs 4 times shorter steps (fix csph/dt, eta 1): 2 s of it, half a
    # period, is enough
    duration = 2.0 if quick else 11.6
    every_ref = cylinder_run(runner, "TL0", 0.081, 0.188, duration, pair="csph/tlsph hourglass 0",
                             tag="_update1")
    every = [cylinder_run(runner, "UL1 d0", 0.081, 0.188, duration,
                          pair="csph/ulsph update 1 distortion 0", tag="_update1"),
             cylinder_run(runner, "PSUL1", 0.081, 0.188, 2.0,
                          pair=f"csph/ulsph update 1 gradient incremental eta {ETA_3D}",
                          tag="_update1")]
    runs += [every_ref] + every

    def every_step(run):
        error, energy, mode = cylinder_measure(run, every_ref)
        return standard_checks(run, energy, mode) + [("tip error vs TL0", error, 0.1,
                                                      error <= 0.1)]
    cases += [(f"cylinder 0.188 m/s, update every step, {duration if r is every[0] else 2.0} s",
               r, every_step) for r in every]

    fine = 0.0648 if quick else 0.0405
    reference = cylinder_run(runner, "TL0", fine, 0.188, 2.0, pair="csph/tlsph hourglass 0",
                             tag="_small_strain")
    regular = cylinder_run(runner, "TL0", 0.081, 0.188, 2.0, pair="csph/tlsph hourglass 0",
                           tag="_small_strain")
    perturbed = [cylinder_run(runner, label, 0.081, 0.188, 2.0, pair=pair, tag="_perturbed",
                              perturb=0.2)
                 for label, pair in FORMULATIONS if label in ("TL0", "TL", "UL3", "PSUL3")]
    runs += [reference, regular] + perturbed

    def irregular(run):
        error, energy, mode = cylinder_measure(run, reference)
        bound = 2.0 * tip_error(regular, reference)
        return standard_checks(run, energy) + [
            (f"tip error vs h = {fine} TL0 (bound: twice the regular lattice's)", error, bound,
             error <= bound)]
    cases += [("cylinder 0.188 m/s, particles perturbed by 20 % h", r, irregular)
              for r in perturbed]

    incompressible = "neohookean mu 333555.7038 kappa 166666666.7"
    stiff = [] if quick else [
        cylinder_run(runner, label, 0.081, 0.188, 1.0, pair=pair, tag="_nu0.499",
                     material=incompressible)
        for label, pair in FORMULATIONS if label in ("TL", "UL3")]
    coarse = [cylinder_run(runner, label, 0.32 / 3.0, 1.88, 2.0 if quick else 4.0, pair=pair,
                           tag="_coarse")
              for label, pair in FORMULATIONS if label in ("TL", "UL3", "PSUL3", "PSUL20")]
    runs += stiff + coarse
    cases += [("cylinder 0.188 m/s, nu = 0.499, 1 s", r, stable_without_modes) for r in stiff]
    cases += [("cylinder 1.88 m/s, 4 particles across the radius", r, stable_without_modes)
              for r in coarse]

    large_ref = cylinder_run(runner, "TL0", 0.081, 1.88, 4.5, pair="csph/tlsph hourglass 0",
                             tag="_large")
    large = [cylinder_run(runner, label, 0.081, 1.88, 4.5, pair=pair, tag="_large")
             for label, pair in FORMULATIONS if label in ("TL", "UL3", "PSUL3")]
    runs += [large_ref] + large

    def paper_amplitude(run):
        error, energy, mode = cylinder_measure(run, large_ref)
        out_of_plane = float(np.max(np.abs(run.column("v_uy")))) if run.series else math.nan
        amplitude = float(np.max(np.abs(large_ref.column("v_ux"))))
        return standard_checks(run, energy) + [
            ("tip error vs TL0", error, 0.05, error <= 0.05),
            ("out-of-plane tip / amplitude", out_of_plane / amplitude, 1e-6,
             out_of_plane <= 1e-6 * amplitude)]
    cases += [("cylinder 1.88 m/s, 4.5 s (update 3 for UL)", r, paper_amplitude) for r in large]
    return runs, cases


def stable_without_modes(run):
    return standard_checks(run, *energy_and_mode(run))


def plate_cases(quick):
    """the oscillating plate (dx = H/10) over 5 periods"""
    periods = 1 if quick else 5
    styles = [("TL0", "csph/tlsph hourglass 0"), ("TL", "csph/tlsph"),
              ("UL1", "csph/ulsph update 1"), ("UL3", "csph/ulsph update 3"),
              ("UL20", "csph/ulsph update 20"),
              ("UL20 d0.05", "csph/ulsph update 20 distortion 0.05"),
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
        for label, pair in (("TL0", "csph/tlsph hourglass 0"), ("TL", "csph/tlsph"),
                            ("UL3", "csph/ulsph update 3")):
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
    for label, pair in (("TL", "csph/tlsph"), ("UL3 d0", "csph/ulsph update 3 distortion 0"),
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
             "defaults; PUL, PSUL: the paper's incremental forms; d0: every stencil rebuilt at "
             "every update.", "",
             "| case | formulation | verdict | checks |", "|---|---|---|---|"]
    csv = ["case,formulation,pass,checks,note"]
    for case, run, checks in cases:
        passed, detail = verdict(checks(run))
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


# ---------------------------------------------------------------- performance


def performance(runner, quick, info):
    """the cylinder at h = 0.0405 (15633 particles), one run at a time, 1 rank (and TL on 2
    ranks, and on 2 OpenMP threads):
    cost per particle-step, the ratios the performance targets name, and memory; each case
    is run three times and the fastest run kept"""
    big, small = (0.054, 0.081) if quick else (0.0405, 0.081)
    steps = 100 if quick else 600
    runs, parallel = [], []
    # every case three times, interleaved, keeping the fastest: the host's speed drifts by tens
    # of %. The speed-ups come from runs made back to back: TL on 1 rank, 2 ranks, 2 threads.
    for repeat in (1, 2, 3):
        first = len(runs)
        one = cylinder_run(runner, "TL", big, 1.88, 0, pair="csph/tlsph",
                           tag=f"_perf{repeat}_np1", steps=steps)
        two = cylinder_run(runner, "TL", big, 1.88, 0, pair="csph/tlsph",
                           tag=f"_perf{repeat}_np2", steps=steps)
        two.ranks = 2
        threads = cylinder_run(runner, "TL omp2", big, 1.88, 0, pair="csph/tlsph",
                               tag=f"_perf{repeat}_omp2", steps=steps)
        threads.args += ["-sf", "omp", "-pk", "omp", "2"]
        runs += [one, two, threads]
        parallel.append((one, two, threads))
        for h in (big, small):
            for label, pair in PERFORMANCE_FORMS:
                runs.append(cylinder_run(runner, label, h, 1.88, 0, pair=pair,
                                         tag=f"_perf{repeat}", steps=steps))
            runs.append(cylinder_run(runner, "MACHDYN hg10", h, 1.88, 0, hg=10.0,
                                     tag=f"_perf{repeat}", steps=steps))
        # the history (tip, energies, mode indicator) every 100 steps, not 10: the scene
        # measures the solver, not the diagnostics
        for run in runs[first:]:
            run.args += ["-var", "sample", "100"]
    runner.execute(runs, jobs=1)
    by = {}
    for run in runs:
        key = (run.label, run.resolution, run.ranks)
        if key not in by or (run.log.get("loop") or math.inf) < (by[key].log.get("loop") or
                                                                  math.inf):
            by[key] = run
    rows = []
    for run in by.values():
        if run.ranks > 1:
            continue
        row = dict(cost(run, math.nan), scene="performance", formulation=run.label,
                   resolution=f"h={run.resolution:g}", particles=run.log.get("atoms"),
                   note=failure_note(run))
        rows.append(row)
    for row in rows:
        for key in COLUMNS:
            row.setdefault(key, "")
    write_table(runner.out, "performance", rows, COLUMNS)

    def per_step(label, h=big, ranks=1):
        run = by[(label, h, ranks)]
        return cost(run, math.nan)["us_per_particle_step"]

    def marginal_memory(label):
        a, b = by[(label, big, 1)], by[(label, small, 1)]
        natoms = (a.log.get("atoms") or 0) - (b.log.get("atoms") or 0)
        return (a.rss_kb - b.rss_kb) * 1024.0 / natoms if natoms > 0 else math.nan

    tl, machdyn = per_step("TL"), per_step("MACHDYN hg10")
    plain = per_step("TL0")
    # the best of the back-to-back triples; wall times, as LAMMPS counts threads as procs
    def loop(run):
        return run.log.get("loop") or math.inf
    speedup = max(loop(one) / loop(two) for one, two, _ in parallel)
    threaded = max(loop(one) / loop(threads) for one, _, threads in parallel)
    memory = {label: marginal_memory(label) for label, _ in PERFORMANCE_FORMS}
    heaviest = max(memory, key=memory.get)
    targets = [
        ("TL µs per particle-step", tl, "<= 0.2", tl <= 0.2),
        ("TL (hourglass control) / TL0", tl / plain, "<= 1.3", tl / plain <= 1.3),
        ("TL / MACHDYN hg10", tl / machdyn, "<= 1/3", tl / machdyn <= 1.0 / 3.0),
        ("PSUL3 / TL", per_step("PSUL3") / tl, "<= 2", per_step("PSUL3") / tl <= 2.0),
        ("PSUL20 / TL", per_step("PSUL20") / tl, "<= 1.3", per_step("PSUL20") / tl <= 1.3),
        ("UL3 / TL", per_step("UL3") / tl, "<= 2", per_step("UL3") / tl <= 2.0),
        ("UL20 / TL", per_step("UL20") / tl, "<= 1.3", per_step("UL20") / tl <= 1.3),
        ("UL3 d0 / TL (every row rebuilt)", per_step("UL3 d0") / tl, "<= 2",
         per_step("UL3 d0") / tl <= 2.0),
        ("UL20 d0 / TL (every row rebuilt)", per_step("UL20 d0") / tl, "<= 1.3",
         per_step("UL20 d0") / tl <= 1.3),
        ("PUL3 / TL", per_step("PUL3") / tl, "<= 2", per_step("PUL3") / tl <= 2.0),
        ("PUL20 / TL", per_step("PUL20") / tl, "<= 1.3", per_step("PUL20") / tl <= 1.3),
        ("2 ranks / 1 rank speed-up (TL)", speedup, ">= 1.8", speedup >= 1.8),
        ("2 OpenMP threads / 1 thread speed-up (TL, csph/tlsph/omp)", threaded, ">= 1.8",
         threaded >= 1.8),
        ("TL / MACHDYN memory per particle", memory["TL"] / marginal_memory("MACHDYN hg10"),
         "< 1", memory["TL"] < marginal_memory("MACHDYN hg10")),
        (f"largest CSPH memory per particle ({heaviest}) / MACHDYN",
         memory[heaviest] / marginal_memory("MACHDYN hg10"), "< 1",
         memory[heaviest] < marginal_memory("MACHDYN hg10")),
    ]
    natoms = by[("TL", big, 1)].log.get("atoms")
    lines = ["## Performance (cylinder, one run at a time)", "",
             f"{natoms} particles (h = {big}), {steps} steps from the initial state at "
             f"1.88 m/s, PSUL with eta = {ETA_3D}; the fastest of three runs of each case, "
             f"wall time of the run loop (setup excluded) on 1 rank, per "
             f"particle-step; 2 ranks, or 2 threads of csph/tlsph/omp (wall time), for the "
             f"speed-ups. Memory: peak RSS of the process, and "
             f"per particle the difference of peak RSS between h = {big} and h = {small} "
             f"over the difference of particles.", "",
             "| target | measured | goal | met |", "|---|---:|---|---|"]
    lines += [f"| {name} | {value:.3g} | {goal} | {'yes' if ok else 'NO'} |"
              for name, value, goal, ok in targets]
    lines += ["", "| formulation | µs/particle-step | pair µs/particle-step | peak RSS MB | "
              "bytes/particle (marginal) |", "|---|---:|---:|---:|---:|"]
    for label in [f[0] for f in PERFORMANCE_FORMS] + ["MACHDYN hg10"]:
        run = by[(label, big, 1)]
        c = cost(run, math.nan)
        lines.append(f"| {label} | {c['us_per_particle_step']:.3f} | "
                     f"{c['pair_us_per_particle_step']:.3f} | {run.rss_kb / 1024:.0f} | "
                     f"{marginal_memory(label):.0f} |")
    for name, value, goal, ok in targets:
        print(f"TARGET {name}: {value:.3g} (goal {goal}) {'met' if ok else 'NOT met'}",
              flush=True)
    with open(os.path.join(runner.out, "performance_targets.md"), "w") as out:
        out.write("\n".join(lines[2:]) + "\n")
    return lines
