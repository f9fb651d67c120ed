"""The scenes of the benchmark suite: what each runs, how its error is measured, and the
tables and plots it writes. See doc/benchmarks.md for what the numbers mean."""
import math
import os

import numpy as np

from report import cost, write_table, plot_error_cost
from runner import Run

ALL = ["bar", "cylinder", "cylinder_small", "hard", "performance"]

# The stabilisation parameter: the paper's 0.3 in 1-D; in 3-D, where the lattice symbol of the
# stabilised gradient with h = (R/2)(1,1,1) is about 3.5 times weaker (method.md, Appendix A),
# 1.0 (pair_csph_ulsph.rst, "Choosing eta")
ETA_1D, ETA_3D = 0.3, 1.0


def formulations(eta):
    """CSPH formulations: (label, pair style); the 1-D bar adds "active x" """
    return [("TL", "csph/tlsph"), ("UL3", "csph/ulsph update 3"),
            ("UL20", "csph/ulsph update 20"), ("SUL3", f"csph/ulsph update 3 eta {eta}"),
            ("SUL20", f"csph/ulsph update 20 eta {eta}")]


FORMULATIONS = formulations(ETA_3D)
MACHDYN = [("MACHDYN hg0", 0.0), ("MACHDYN hg10", 10.0)]

# bar parameter set A: L = 1 m, c = 500 m/s, v0 = 5 m/s
BAR_C, BAR_L = 500.0, 1.0
# cylinder: CSPH columns of <out>.tip.dat, and MACHDYN's
CYL_CSPH = {"t": 1, "u": slice(2, 5), "energy": 8, "mode_max": 9, "mode_ave": 10}
CYL_MACHDYN = {"t": 1, "u": slice(2, 5), "energy": 5}
COLUMNS = ["scene", "formulation", "resolution", "particles", "steps", "ranks", "wall_s",
           "wall_per_sim_s", "us_per_particle_step", "pair_us_per_particle_step", "error",
           "energy_drift", "mode_ave_max", "peak_rss_mb", "note"]


def run_scene(name, runner, quick, info):
    return {"bar": bar, "cylinder": cylinder_large, "cylinder_small": cylinder_small,
            "hard": hard_cases, "performance": performance}[name](runner, quick, info)


def here(*parts):
    return os.path.join(os.path.dirname(os.path.abspath(__file__)), *parts)


def example(*parts):
    return os.path.join(os.path.dirname(here()), "examples", *parts)


def drift(energy):
    energy = np.asarray(energy)
    return float(np.max(np.abs(energy - energy[0])) / abs(energy[0])) if len(energy) else math.nan


def failure_note(run):
    if run.rc == 0:
        return ""
    t = run.series[-1][1] if run.series else 0.0
    reason = (run.log.get("error") or f"exit code {run.rc}").replace("|", "/")
    return f"failed near t = {t:.4g}: {reason[:160]}"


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
        error = float(np.sqrt(np.mean(((rows[:, 2] - rows[:, 3]) / umax) ** 2)))
    return error, drift(rows[:, 6]) if len(rows) else math.nan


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
            f"max |E - E0|/E0; cost on one core (two runs at a time). SUL: eta = {ETA_1D}."]
    return text + finish_scene(runner, "bar", rows, "1-D bar: error against cost")


# ---------------------------------------------------------------- cylinder


def cylinder_data(runner, spacing, style="csph", perturb=0.0):
    name = f"cyl_{spacing:g}{'_p%g' % perturb if perturb else ''}_{style}.data"
    if not os.path.exists(runner.path(name)):
        command = ["/usr/bin/python3", example("cylinder", "make_cylinder.py"), "--spacing",
                   str(spacing), "--style", style, name]
        if perturb:
            command += ["--perturb", str(perturb), "--seed", "7"]
        runner.shell(command)
    return name


def cylinder_run(runner, label, spacing, vx, tend, pair=None, hg=None, tag="", perturb=0.0,
                 material=None, steps=0):
    name = f"cyl{tag}_{label.replace(' ', '_')}_h{spacing:g}"
    if hg is None:
        args = ["-in", example("cylinder", "in.cylinder"), "-var", "pair", pair]
        if material:
            args += ["-var", "material", material]
    else:
        args = ["-in", here("in.machdyn_cylinder"), "-var", "hg", str(hg)]
    style = "csph" if hg is None else "smd"
    args += ["-var", "data", cylinder_data(runner, spacing, style, perturb), "-var", "spacing",
             str(spacing), "-var", "vx", str(vx), "-var", "tend", str(tend), "-var", "steps",
             str(steps), "-var", "out", name]
    run = Run(name, args)
    run.series_file = f"{name}.tip.dat"
    run.label, run.resolution, run.columns = label, spacing, CYL_CSPH if hg is None else CYL_MACHDYN
    return run


def tip_history(run):
    rows = np.array(run.series) if run.series else np.zeros((0, 11))
    if not len(rows):
        return rows[:, :1].ravel(), np.zeros((0, 3))
    return rows[:, run.columns["t"]], rows[:, run.columns["u"]]


def tip_error(run, reference):
    """rms over time of |u_tip - u_ref| / max |u_ref|, the reference interpolated in time"""
    if run.rc != 0 or not run.series:
        return math.nan
    t, u = tip_history(run)
    tr, ur = tip_history(reference)
    keep = t <= tr[-1]
    ref = np.column_stack([np.interp(t[keep], tr, ur[:, c]) for c in range(3)])
    scale = np.max(np.linalg.norm(ur, axis=1))
    return float(np.sqrt(np.mean(np.sum((u[keep] - ref) ** 2, axis=1))) / scale)


def energy_and_mode(run):
    """energy drift and the largest mean zero-energy-mode indicator (CSPH runs) of a run"""
    rows = np.array(run.series) if run.series else None
    energy = drift(rows[:, run.columns["energy"]]) if rows is not None else math.nan
    mode = float(np.max(rows[:, run.columns["mode_ave"]])) \
        if rows is not None and "mode_ave" in run.columns else math.nan
    return energy, mode


def cylinder_measure(run, reference):
    return (tip_error(run, reference),) + energy_and_mode(run)


def cylinder_scene(runner, quick, scene, vx, tend, with_machdyn, title):
    sizes = [0.081] if quick else [0.081, 0.0648, 0.054]
    finest = 0.0648 if quick else 0.0405
    reference = cylinder_run(runner, "TL", finest, vx, tend, pair="csph/tlsph", tag=f"_{scene}")
    runs = [cylinder_run(runner, label, h, vx, tend, pair=pair, tag=f"_{scene}")
            for h in sizes for label, pair in FORMULATIONS]
    if with_machdyn:
        runs += [cylinder_run(runner, label, h, vx, tend, hg=hg, tag=f"_{scene}")
                 for h in sizes for label, hg in MACHDYN]
    runner.execute([reference] + runs)
    rows = []
    for run in runs:
        error, energy, mode = cylinder_measure(run, reference)
        rows.append(dict(cost(run, tend), scene=scene, formulation=run.label,
                         resolution=f"h={run.resolution:g}", particles=run.log.get("atoms"),
                         error=error, energy_drift=energy, mode_ave_max=mode,
                         note=failure_note(run)))
    text = [f"## {title}", "",
            f"Tip (top-centre) displacement history to t = {tend} s against total Lagrangian "
            f"CSPH at h = {finest} ({reference.log.get('atoms')} particles), the finest "
            f"affordable resolution (not a Richardson extrapolation): error = rms over time of "
            f"|u - u_ref| / max |u_ref|. Energy drift = max |E - E0|/E0; mode = largest mean "
            f"zero-energy-mode indicator (compute csph/atom nonaffine). Initial velocity "
            f"{vx} m/s; SUL: eta = {ETA_3D}."]
    text += convergence_note(rows, sizes)
    return text + finish_scene(runner, scene, rows, title)


def convergence_note(rows, sizes):
    """observed order of the TL tip error between successive resolutions"""
    tl = {r["resolution"]: r["error"] for r in rows if r["formulation"] == "TL"}
    errors = [tl.get(f"h={h:g}", math.nan) for h in sizes]
    orders = [math.log(errors[i] / errors[i + 1]) / math.log(sizes[i] / sizes[i + 1])
              for i in range(len(sizes) - 1) if errors[i] > 0 and errors[i + 1] > 0]
    if not orders:
        return []
    return ["", "Observed order of the TL error against the reference: " +
            ", ".join(f"{p:.2f}" for p in orders) + " (between successive resolutions)."]


def cylinder_large(runner, quick, info):
    return cylinder_scene(runner, quick, "cylinder", 1.88, 2.5, False,
                          "3-D bending cylinder at the paper's 1.88 m/s (CSPH only)")


def cylinder_small(runner, quick, info):
    return cylinder_scene(runner, quick, "cylinder_small", 0.188, 2.0, True,
                          "3-D bending cylinder at 0.188 m/s (small strain), with MACHDYN")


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


def hard_cases(runner, quick, info):
    cases = []    # (case, run, checks-function)
    # reference update every step: 20 periods of the bar, 3 of the cylinder (stabilised UL)
    bar_periods = 5 if quick else 20
    tl_long = bar_run("TL", 40, periods=bar_periods, pair="csph/tlsph", tag="_long")
    sul1 = bar_run("SUL1", 40, periods=bar_periods, pair=f"csph/ulsph update 1 eta {ETA_1D}",
                   tag="_long")
    ul1 = bar_run("UL1", 40, periods=bar_periods, pair="csph/ulsph update 1", tag="_long")
    runs = [tl_long, sul1, ul1]

    def update_every_step(run):
        error, energy = bar_measure(run)
        tl_error = bar_measure(tl_long)[0]
        return standard_checks(run, energy) + [
            ("error / TL error", error / tl_error, 1.5, error <= 1.5 * tl_error)]
    cases += [(f"bar, update every step, {bar_periods} periods", r, update_every_step)
              for r in (sul1, ul1)]

    cyl_periods_t = 4.0 if quick else 11.6
    cyl_tl = cylinder_run(runner, "TL", 0.081, 0.188, cyl_periods_t, pair="csph/tlsph",
                          tag="_update1")
    cyl_sul1 = cylinder_run(runner, "SUL1", 0.081, 0.188, cyl_periods_t,
                            pair=f"csph/ulsph update 1 eta {ETA_3D}", tag="_update1")
    runs += [cyl_tl, cyl_sul1]

    def cylinder_every_step(run):
        error, energy, mode = cylinder_measure(run, cyl_tl)
        return standard_checks(run, energy, mode) + [("tip error vs TL", error, 0.1,
                                                      error <= 0.1)]
    cases.append((f"cylinder 0.188 m/s, update every step, {cyl_periods_t} s (~"
                  f"{cyl_periods_t / 3.87:.1f} periods)", cyl_sul1, cylinder_every_step))

    # large amplitude: the bar at v0/c = 0.05
    large = [bar_run(label, 40, v0=25.0, pair=pair, tag="_v25")
             for label, pair in formulations(ETA_1D) if label in ("TL", "UL3", "SUL3")]
    runs += large

    def large_amplitude(run):
        error, energy = bar_measure(run)
        return standard_checks(run, energy) + [("rms error", error, 0.2, error <= 0.2)]
    cases += [("bar at v0/c = 0.05", r, large_amplitude) for r in large]

    # irregular particles: the cylinder perturbed by up to 20 % of the spacing, against the
    # reference of the cylinder_small scene (the same runs, done once if both scenes run)
    fine = 0.0648 if quick else 0.0405
    reference = cylinder_run(runner, "TL", fine, 0.188, 2.0, pair="csph/tlsph",
                             tag="_cylinder_small")
    regular = cylinder_run(runner, "TL", 0.081, 0.188, 2.0, pair="csph/tlsph",
                           tag="_cylinder_small")
    perturbed = [cylinder_run(runner, label, 0.081, 0.188, 2.0, pair=pair, tag="_perturbed",
                              perturb=0.2)
                 for label, pair in FORMULATIONS if label in ("TL", "SUL3")]
    runs += [reference, regular] + perturbed

    def irregular(run):
        error, energy, mode = cylinder_measure(run, reference)
        bound = 2.0 * tip_error(regular, reference)
        return standard_checks(run, energy) + [
            (f"tip error vs h = {fine} TL (bound: twice the regular lattice's)", error, bound,
             error <= bound)]
    cases += [("cylinder 0.188 m/s, particles perturbed by 20 % h", r, irregular)
              for r in perturbed]

    # near-incompressible: nu = 0.499 (E = 1 MPa)
    incompressible = "neohookean mu 333555.7038 kappa 166666666.7"
    stiff = [] if quick else [
        cylinder_run(runner, label, 0.081, 0.188, 1.0, pair=pair, tag="_nu0.499",
                     material=incompressible)
        for label, pair in FORMULATIONS if label in ("TL", "SUL3")]
    runs += stiff

    def stable_without_modes(run):
        return standard_checks(run, *energy_and_mode(run))
    cases += [("cylinder 0.188 m/s, nu = 0.499, 1 s", r, stable_without_modes) for r in stiff]

    # twisting column
    runner.shell(["/usr/bin/python3", here("make_column.py"), "column.data"])
    twist = [Run(f"column_{label}", ["-in", here("in.csph_column"), "-var", "data",
                                      "column.data", "-var", "pair", pair, "-var", "out",
                                      f"column_{label}", "-var", "tend",
                                      "0.1" if quick else "0.3"])
             for label, pair in FORMULATIONS if label in ("TL", "SUL3")]
    for run in twist:
        run.series_file = f"{run.name}.tip.dat"
        run.columns = CYL_CSPH
    runs += twist
    cases += [("twisting column, omega 100 rad/s", r, stable_without_modes) for r in twist]

    # coarse: 4 particles across the radius (h = R/3), the paper's amplitude
    coarse = [cylinder_run(runner, label, 0.32 / 3.0, 1.88, 2.0 if quick else 4.0, pair=pair,
                           tag="_coarse")
              for label, pair in FORMULATIONS if label in ("TL", "SUL3", "SUL20")]
    runs += coarse
    cases += [("cylinder 1.88 m/s, 4 particles across the radius", r, stable_without_modes)
              for r in coarse]

    runner.execute(runs)
    lines = ["## Hard cases", "",
             "Each case passes when every check holds. Energy drift = max |E - E0|/E0; mean "
             "mode indicator = largest over time of the particle mean of compute csph/atom "
             "nonaffine (the fraction of the partner offsets that F does not explain).", "",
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
    """the cylinder at h = 0.0405 (15633 particles), one run at a time, 1 rank (and TL on 2):
    cost per particle-step, the ratios the performance targets name, and memory; each case
    is run twice and the faster run kept"""
    big, small = (0.054, 0.081) if quick else (0.0405, 0.081)
    steps = 100 if quick else 600
    runs = []
    # every case twice, interleaved, keeping the faster: the host's speed drifts by tens of %
    for repeat in (1, 2):
        for h in (big, small):
            for label, pair in FORMULATIONS:
                runs.append(cylinder_run(runner, label, h, 1.88, 0, pair=pair,
                                         tag=f"_perf{repeat}", steps=steps))
            runs.append(cylinder_run(runner, "MACHDYN hg10", h, 1.88, 0, hg=10.0,
                                     tag=f"_perf{repeat}", steps=steps))
        two = cylinder_run(runner, "TL", big, 1.88, 0, pair="csph/tlsph",
                           tag=f"_perf{repeat}_np2", steps=steps)
        two.ranks = 2
        runs.append(two)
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
    speedup = tl / (per_step("TL", ranks=2) / 2.0)
    targets = [
        ("TL µs per particle-step", tl, "<= 1", tl <= 1.0),
        ("TL / MACHDYN hg10", tl / machdyn, "<= 1/3", tl / machdyn <= 1.0 / 3.0),
        ("SUL3 / TL", per_step("SUL3") / tl, "<= 2.5", per_step("SUL3") / tl <= 2.5),
        ("UL3 / TL", per_step("UL3") / tl, "<= 1.5", per_step("UL3") / tl <= 1.5),
        ("UL20 / TL", per_step("UL20") / tl, "<= 1.5", per_step("UL20") / tl <= 1.5),
        ("2 ranks / 1 rank speed-up (TL)", speedup, ">= 1.8", speedup >= 1.8),
        ("TL / MACHDYN memory per particle", marginal_memory("TL") /
         marginal_memory("MACHDYN hg10"), "< 1",
         marginal_memory("TL") < marginal_memory("MACHDYN hg10")),
    ]
    natoms = by[("TL", big, 1)].log.get("atoms")
    lines = ["## Performance (cylinder, one run at a time)", "",
             f"{natoms} particles (h = {big}), {steps} steps from the initial state at "
             f"1.88 m/s, SUL with eta = {ETA_3D}; the faster of two runs of each case, "
             f"wall time of the run loop (setup excluded) on 1 rank, per "
             f"particle-step; 2 ranks for the speed-up. Memory: peak RSS of the process, and "
             f"per particle the difference of peak RSS between h = {big} and h = {small} "
             f"over the difference of particles.", "",
             "| target | measured | goal | met |", "|---|---:|---|---|"]
    lines += [f"| {name} | {value:.3g} | {goal} | {'yes' if ok else 'NO'} |"
              for name, value, goal, ok in targets]
    lines += ["", "| formulation | µs/particle-step | pair µs/particle-step | peak RSS MB | "
              "bytes/particle (marginal) |", "|---|---:|---:|---:|---:|"]
    for label in [f[0] for f in FORMULATIONS] + ["MACHDYN hg10"]:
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
