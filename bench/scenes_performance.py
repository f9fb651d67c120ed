"""The performance scene of the benchmark suite: the cylinder at h = 0.0405 (15633 particles),
one run at a time, every case three times and the fastest kept: cost per particle-step, the
ratios the performance targets name, the speed-ups on 2 ranks and 2 OpenMP threads, and memory.
See doc/benchmarks.md for what the numbers mean."""
import math
import os
import shutil
import subprocess

from instructions import counted, per_particle_step
from report import cost, write_table
from runner import failure_note
from scenes_common import ETA_3D, PERFORMANCE_FORMS, COLUMNS, cylinder_run
from scenes_flow import flow_run
from scenes_taylor import taylor_run

# the plastic cost and its scaling: the Taylor bar at 0.54 mm (6540 particles) for its first
# 10 us, the J2 copper against its elastic response (neo-Hookean, the same moduli), with the
# history every 200 steps (the scene measures the solver, not the diagnostics)
TAYLOR_SPACING, TAYLOR_TIME, TAYLOR_SAMPLE = 0.00054, 1.0e-5, 200
# the ranks' boundaries follow the pair time along the bar (in.taylor_bar -var balance)
TAYLOR_BALANCE = 100
# the time step of the plastic scene (issue 28, goal 3): the whole impact at 0.81 mm (818
# particles) with the default, yield-limited hourglass energy and with the quadratic one
STEP_SPACING = 0.00081
# the updated Lagrangian where it is needed: the flow round at D/dx = 10 (10000 particles) for
# its first 0.02 D of travel, with its default pair style, against TL (which fails later)
FLOW_RESOLUTION, FLOW_TRAVEL, FLOW_UL = 10, "0.02", "csph/ulsph update 20"
# instructions per particle-step (callgrind): the cylinder at h = 0.081 (1845 particles)
# between 40 and 100 steps, the Taylor bar at 0.81 mm between 0.3 and 0.6 us
COUNT_SPACING, COUNT_STEPS, COUNTED_FORMS = 0.081, (40, 100), ("TL0", "TL", "UL20")
COUNT_TAYLOR_TIMES = (3.0e-7, 6.0e-7)
# LAMMPS's switches for 2 OpenMP threads
OMP2 = ("-sf", "omp", "-pk", "omp", "2")


def performance(runner, quick, info):
    """the cylinder at h = 0.0405 (15633 particles), one run at a time, 1 rank (and TL on 2
    ranks, and on 2 OpenMP threads): cost per particle-step, the ratios the performance
    targets name, and memory; the Taylor bar and the flow round for the plastic targets; the
    instructions of a few cases (callgrind). Each timed case is run three times (once with
    --quick) and the fastest run kept"""
    big, small = (0.054, 0.081) if quick else (0.0405, 0.081)
    steps = 100 if quick else 600
    repeats = 1 if quick else 3
    runs, parallel = performance_runs(runner, big, small, steps, repeats)
    plastic, plastic_parallel = taylor_cost_runs(runner, repeats)
    flow, flow_parallel = flow_cost_runs(runner, repeats, "0.004" if quick else FLOW_TRAVEL)
    stepping = time_step_runs(runner, repeats)
    round_trips = [cache_line_round_trip(runner)]
    runner.execute(runs + plastic + flow + stepping, jobs=1)
    round_trips.append(cache_line_round_trip(runner))
    # instruction counts do not depend on what else runs
    counts = instruction_runs(runner) if shutil.which("valgrind") and not quick else []
    runner.execute([run for _, short, long in counts for run in (short, long)])
    by = fastest(runs + plastic + flow + stepping)
    write_performance_table(runner, by)
    targets = performance_targets(by, big, small, parallel) + \
        plastic_targets(by, plastic_parallel) + flow_targets(by, flow_parallel) + \
        [time_step_target(by)]
    lines = performance_lines(by, big, small, steps, repeats, targets) + \
        instruction_lines(counts) + round_trip_lines(round_trips)
    for name, value, goal, ok in targets:
        print(f"TARGET {name}: {value:.3g} (goal {goal}) {'met' if ok else 'NOT met'}",
              flush=True)
    with open(os.path.join(runner.out, "performance_targets.md"), "w") as out:
        out.write("\n".join(lines[2:]) + "\n")
    return lines


def performance_runs(runner, big, small, steps, repeats):
    """every case `repeats` times, interleaved; returns the runs and the back-to-back triples
    (TL on 1 rank, 2 ranks, 2 threads) of the speed-ups"""
    runs, parallel = [], []
    # every case three times (once with --quick), interleaved, keeping the fastest: the host's
    # speed drifts by tens of %. The speed-ups come from runs made back to back: TL on 1 rank,
    # 2 ranks, 2 threads.
    for repeat in range(1, repeats + 1):
        first = len(runs)
        one = cylinder_run(runner, "TL", big, 1.88, 0, pair="csph/tlsph",
                           tag=f"_perf{repeat}_np1", steps=steps)
        two = cylinder_run(runner, "TL", big, 1.88, 0, pair="csph/tlsph",
                           tag=f"_perf{repeat}_np2", steps=steps)
        two.ranks = 2
        threads = cylinder_run(runner, "TL omp2", big, 1.88, 0, pair="csph/tlsph",
                               tag=f"_perf{repeat}_omp2", steps=steps)
        threads.args += OMP2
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
    return runs, parallel


def taylor_cost_runs(runner, repeats):
    """interleaved repeats of the Taylor bar's first 10 us: elastic and J2 on 1 rank, J2 on 2
    ranks (balanced) and on 2 OpenMP threads; returns the runs and the back-to-back triples of
    the speed-ups"""
    runs, parallel = [], []
    for repeat in range(1, repeats + 1):
        def case(label, extra=(), material="taylor_copper"):
            return taylor_case(runner, f"{label} perf{repeat}", label, TAYLOR_SPACING,
                               material=material, tend=TAYLOR_TIME, extra=extra)
        runs.append(case("Taylor elastic", material="taylor_copper_elastic"))
        triple = scaling_triple(case, "Taylor J2", ("-var", "balance", str(TAYLOR_BALANCE)))
        runs += triple
        parallel.append(triple)
    return runs, parallel


def scaling_triple(case, label, rank_extra=()):
    """case(label, extra) on 1 rank, with rank_extra on 2 ranks, and on 2 OpenMP threads,
    labelled label, label np2 and label omp2"""
    one, two, threads = case(label), case(f"{label} np2", rank_extra), case(f"{label} omp2", OMP2)
    two.ranks = 2
    return one, two, threads


def taylor_case(runner, name, label, spacing, pair="csph/tlsph", material=None, tend=None,
                extra=()):
    """the Taylor bar with a material of examples/taylor_bar (its default if None) to time tend
    (the input's 80 us if None)"""
    run = taylor_run(runner, name, spacing, pair)
    run.label, run.resolution = label, spacing
    if material:
        run.args += ["-var", "material", material]
    if tend:
        run.args += ["-var", "tend", repr(tend)]
    run.args += ["-var", "sample", str(TAYLOR_SAMPLE), *extra]
    return run


def flow_cost_runs(runner, repeats, travel):
    """the flow round's first `travel` D: TL and the UL on 1 rank, the UL on 2 ranks and on 2
    OpenMP threads, interleaved; returns the runs and the back-to-back triples of the UL"""
    runs, parallel = [], []
    for repeat in range(repeats):
        def case(label, extra=(), pair=FLOW_UL):
            run = flow_run(runner, f"{label} perf{repeat}", FLOW_RESOLUTION, pair)
            run.label = label
            run.args += ["-var", "travel", travel, "-var", "sample", "1000", *extra]
            return run
        runs.append(case("flow TL", pair="csph/tlsph"))
        triple = scaling_triple(case, "flow UL20")
        runs += triple
        parallel.append(triple)
    return runs, parallel


def time_step_runs(runner, repeats):
    """the whole Taylor impact at 0.81 mm with the default and with the quadratic energy"""
    return [taylor_case(runner, f"{label} step{repeat}", label, STEP_SPACING, pair=pair)
            for repeat in range(repeats)
            for label, pair in (("Taylor default energy", "csph/tlsph"),
                                ("Taylor quadratic energy", "csph/tlsph hourglass/yield none"))]


def instruction_runs(runner):
    """(label, short run, long run) of each case whose instructions are counted"""
    forms = dict(PERFORMANCE_FORMS)
    bodies = [(label, dict(pair=forms[label])) for label in COUNTED_FORMS] + \
        [("MACHDYN hg10", dict(hg=10.0))]
    cases = []
    for label, style in bodies:
        pair_of_runs = [cylinder_run(runner, label, COUNT_SPACING, 1.88, 0, tag=f"_count{steps}",
                                     steps=steps, **style) for steps in COUNT_STEPS]
        for run in pair_of_runs:
            run.args += ["-var", "sample", "100"]
        cases.append((label, *pair_of_runs))
    for label, material in (("Taylor elastic", "taylor_copper_elastic"),
                            ("Taylor J2", "taylor_copper")):
        cases.append((label, *[taylor_case(runner, f"{label} count{i}", label, STEP_SPACING,
                                           material=material, tend=tend)
                               for i, tend in enumerate(COUNT_TAYLOR_TIMES)]))
    for _, short, long in cases:
        counted(runner, short)
        counted(runner, long)
    return cases


def instruction_lines(cases):
    """the table of instructions per particle-step"""
    if not cases:
        return ["", "Instructions per particle-step: not counted (--quick, or valgrind not "
                "found)."]
    lines = ["", f"Instructions per particle-step (valgrind's callgrind; the cylinder at h = "
             f"{COUNT_SPACING} between {COUNT_STEPS[0]} and {COUNT_STEPS[1]} steps, the Taylor "
             f"bar at {STEP_SPACING * 1e3:g} mm between {COUNT_TAYLOR_TIMES[0] * 1e6:g} and "
             f"{COUNT_TAYLOR_TIMES[1] * 1e6:g} us):", "",
             "| case | instructions per particle-step |", "|---|---:|"]
    lines += [f"| {label} | {per_particle_step(short, long):.0f} |"
              for label, short, long in cases]
    return lines


def cache_line_round_trip(runner):
    """ns for a cache line to go from CPU 0 to CPU 1 and back (bench/cache_line_round_trip.c,
    built with the system's C compiler); nan where it cannot be built or run"""
    program = runner.path("cache_line_round_trip")
    source = os.path.join(os.path.dirname(os.path.abspath(__file__)), "cache_line_round_trip.c")
    try:
        if not os.path.exists(program):
            subprocess.run(["cc", "-O2", "-pthread", source, "-o", program], check=True,
                           capture_output=True)
        done = subprocess.run([program], check=True, capture_output=True, text=True,
                              timeout=60)
        return float(done.stdout)
    except (OSError, ValueError, subprocess.SubprocessError):
        return math.nan


def round_trip_lines(round_trips):
    """the host's cross-CPU latency before and after the timed runs"""
    before, after = round_trips
    return ["", f"Round trip of a cache line between CPUs 0 and 1 "
            f"(bench/cache_line_round_trip.c): {before:.0f} ns before the timed runs, "
            f"{after:.0f} ns after them. The 2-thread runs move the threads' force arrays "
            f"between the two CPUs every step; the 2-rank runs exchange only their ghosts."]


def speedups(parallel):
    """the best speed-ups of 2 ranks and of 2 threads over the back-to-back triples (wall
    times, as LAMMPS counts threads as procs)"""
    return (max(loop(one) / loop(two) for one, two, _ in parallel),
            max(loop(one) / loop(threads) for one, _, threads in parallel))


def flow_targets(by, parallel):
    """(name, measured, goal, met): the UL's cost against TL's on the flow round, and its
    speed-ups"""
    ratio = per_step(by, "flow UL20", FLOW_RESOLUTION) / per_step(by, "flow TL", FLOW_RESOLUTION)
    speedup, threaded = speedups(parallel)
    return [("flow round: csph/ulsph update 20 / TL per particle-step (D/dx = 10)", ratio,
             "<= 1.3", ratio <= 1.3),
            ("2 ranks / 1 rank speed-up (flow round, UL)", speedup, ">= 1.8", speedup >= 1.8),
            ("2 OpenMP threads / 1 thread speed-up (flow round, UL)", threaded, ">= 1.8",
             threaded >= 1.8)]


def time_step_target(by):
    """(name, measured, goal, met): the wall time of the Taylor impact with the default energy
    over that with the quadratic one"""
    ratio = loop(by[("Taylor default energy", STEP_SPACING, 1)]) / \
        loop(by[("Taylor quadratic energy", STEP_SPACING, 1)])
    return (f"Taylor bar {STEP_SPACING * 1e3:g} mm to 80 us, default / quadratic hourglass "
            f"energy, wall time", ratio, "<= 2", ratio <= 2.0)


def plastic_targets(by, parallel):
    """(name, measured, goal, met) of the plastic scene's targets: J2 against the elastic
    response per particle-step, and the speed-ups of 2 ranks and 2 threads"""
    elastic = per_step(by, "Taylor elastic", TAYLOR_SPACING)
    j2 = per_step(by, "Taylor J2", TAYLOR_SPACING)
    speedup, threaded = speedups(parallel)
    return [("J2 / elastic TL (Taylor bar)", j2 / elastic, "<= 1.5", j2 / elastic <= 1.5),
            ("2 ranks / 1 rank speed-up (Taylor bar, J2, balanced)", speedup, ">= 1.8",
             speedup >= 1.8),
            ("2 OpenMP threads / 1 thread speed-up (Taylor bar, J2)", threaded, ">= 1.8",
             threaded >= 1.8)]


def loop(run):
    """wall time of a run's loop; infinite if it has none"""
    return run.log.get("loop") or math.inf


def fastest(runs):
    """the fastest run of each case: {(label, spacing, ranks): run}"""
    by = {}
    for run in runs:
        key = (run.label, run.resolution, run.ranks)
        if key not in by or loop(run) < loop(by[key]):
            by[key] = run
    return by


def write_performance_table(runner, by):
    """performance.csv and performance.md: the single-rank runs"""
    rows = []
    for run in by.values():
        if run.ranks > 1:
            continue
        row = dict(cost(run, math.nan), scene="performance", formulation=run.label,
                   resolution=(f"D/dx={run.resolution:g}" if run.label.startswith("flow")
                               else f"h={run.resolution:g}"), particles=run.log.get("atoms"),
                   note=failure_note(run))
        rows.append(row)
    for row in rows:
        for key in COLUMNS:
            row.setdefault(key, "")
    write_table(runner.out, "performance", rows, COLUMNS)


def per_step(by, label, h, ranks=1):
    """µs per particle-step of the fastest run of a case"""
    run = by[(label, h, ranks)]
    return cost(run, math.nan)["us_per_particle_step"]


def marginal_memory(by, label, big, small):
    """bytes per particle: the difference of peak RSS between the two spacings over the
    difference of particles"""
    a, b = by[(label, big, 1)], by[(label, small, 1)]
    natoms = (a.log.get("atoms") or 0) - (b.log.get("atoms") or 0)
    return (a.rss_kb - b.rss_kb) * 1024.0 / natoms if natoms > 0 else math.nan


def performance_targets(by, big, small, parallel):
    """(name, measured, goal, met) of each performance target"""
    tl, machdyn = per_step(by, "TL", big), per_step(by, "MACHDYN hg10", big)
    plain = per_step(by, "TL0", big)
    speedup, threaded = speedups(parallel)
    memory = {label: marginal_memory(by, label, big, small) for label, _ in PERFORMANCE_FORMS}
    heaviest = max(memory, key=memory.get)
    machdyn_memory = marginal_memory(by, "MACHDYN hg10", big, small)
    # (target, formulation, goal, bound) of the costs per particle-step relative to TL's
    ratios = [("PSUL3 / TL", "PSUL3", "<= 2", 2.0), ("PSUL20 / TL", "PSUL20", "<= 1.3", 1.3),
              ("UL3 / TL", "UL3", "<= 2", 2.0), ("UL20 / TL", "UL20", "<= 1.3", 1.3),
              ("DUL3 d0 / TL (direct form, every row rebuilt)", "DUL3 d0", "<= 2", 2.0),
              ("DUL20 d0 / TL (direct form, every row rebuilt)", "DUL20 d0", "<= 1.3", 1.3),
              ("PUL3 / TL", "PUL3", "<= 2", 2.0), ("PUL20 / TL", "PUL20", "<= 1.3", 1.3)]
    return [
        ("TL µs per particle-step", tl, "<= 0.2", tl <= 0.2),
        ("TL µs per particle-step (issue 28, goal 1)", tl, "<= 0.1", tl <= 0.1),
        ("TL (hourglass control) / TL0", tl / plain, "<= 1.3", tl / plain <= 1.3),
        ("TL / MACHDYN hg10", tl / machdyn, "<= 1/3", tl / machdyn <= 1.0 / 3.0),
    ] + [(name, per_step(by, label, big) / tl, goal, per_step(by, label, big) / tl <= bound)
         for name, label, goal, bound in ratios] + [
        ("2 ranks / 1 rank speed-up (TL)", speedup, ">= 1.8", speedup >= 1.8),
        ("2 OpenMP threads / 1 thread speed-up (TL, csph/tlsph/omp)", threaded, ">= 1.8",
         threaded >= 1.8),
        ("TL / MACHDYN memory per particle", memory["TL"] / machdyn_memory, "< 1",
         memory["TL"] < machdyn_memory),
        (f"largest CSPH memory per particle ({heaviest}) / MACHDYN",
         memory[heaviest] / machdyn_memory, "< 1", memory[heaviest] < machdyn_memory),
    ]


def performance_lines(by, big, small, steps, repeats, targets):
    """the scene's summary: what was run, the targets, and the cost and memory of each
    formulation"""
    natoms = by[("TL", big, 1)].log.get("atoms")
    kept = "the fastest of three runs" if repeats == 3 else "one run"
    lines = ["## Performance (cylinder, one run at a time)", "",
             f"{natoms} particles (h = {big}), {steps} steps from the initial state at "
             f"1.88 m/s, PSUL with eta = {ETA_3D}; {kept} of each case, "
             f"wall time of the run loop (setup excluded) on 1 rank, per "
             f"particle-step; 2 ranks, or 2 threads of csph/tlsph/omp (wall time), for the "
             f"speed-ups. Memory: peak RSS of the process, and "
             f"per particle the difference of peak RSS between h = {big} and h = {small} "
             f"over the difference of particles. The plastic rows: the Taylor bar "
             f"(examples/taylor_bar, {TAYLOR_SPACING * 1e3:g} mm) for its first "
             f"{TAYLOR_TIME * 1e6:g} us, J2 copper against its elastic response "
             f"(taylor_copper_elastic), 1 rank; 2 ranks with -var balance {TAYLOR_BALANCE}, and "
             f"2 threads; the whole impact (80 us) at {STEP_SPACING * 1e3:g} mm with the default "
             f"and the quadratic hourglass energy (hourglass/yield none), wall time. The flow "
             f"round (examples/flow_round, D/dx = {FLOW_RESOLUTION}) for its first "
             f"{FLOW_TRAVEL} D of travel (0.004 D with --quick): csph/tlsph, and `{FLOW_UL}` "
             f"on 1 and 2 ranks and 2 threads.", "",
             "| target | measured | goal | met |", "|---|---:|---|---|"]
    lines += [f"| {name} | {value:.3g} | {goal} | {'yes' if ok else 'NO'} |"
              for name, value, goal, ok in targets]
    lines += ["", "| formulation | µs/particle-step | pair µs/particle-step | peak RSS MB | "
              "bytes/particle (marginal) |", "|---|---:|---:|---:|---:|"]
    for label, h in [(f[0], big) for f in PERFORMANCE_FORMS] + [("MACHDYN hg10", big)] + \
            [("Taylor elastic", TAYLOR_SPACING), ("Taylor J2", TAYLOR_SPACING),
             ("Taylor default energy", STEP_SPACING), ("Taylor quadratic energy", STEP_SPACING),
             ("flow TL", FLOW_RESOLUTION), ("flow UL20", FLOW_RESOLUTION)]:
        run = by[(label, h, 1)]
        c = cost(run, math.nan)
        lines.append(f"| {label} | {c['us_per_particle_step']:.3f} | "
                     f"{c['pair_us_per_particle_step']:.3f} | {run.rss_kb / 1024:.0f} | "
                     f"{marginal_memory(by, label, big, small) if h == big else math.nan:.0f} |")
    return lines
