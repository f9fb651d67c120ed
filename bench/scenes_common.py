"""What the scenes of the benchmark suite share: the formulations each runs, the runs of the 1-D
bar and of the bending cylinder, their measures (error against the exact solution or a
reference run, energy drift, zero-energy-mode indicator), and the table and plot that close an
error-against-cost scene. See doc/benchmarks.md for what the numbers mean."""
import math
import os

import numpy as np

import csph_metrics as metrics
from report import write_table, plot_error_cost
from runner import Run, here, example

# The paper's stabilisation parameter: 0.3 in 1-D; in 3-D, where the lattice symbol of the
# stabilised gradient with h = (R/2)(1,1,1) is about 3.5 times weaker (method.md, Appendix A),
# 1.0 (pair_csph_ulsph.rst, "Choosing eta in 3d")
ETA_1D, ETA_3D = 0.3, 1.0


def formulations(eta):
    """CSPH formulations: (label, pair style); the 1-D bar adds "active x". TL0 is the total
    Lagrangian form without hourglass control, TL and UL the package defaults (hourglass 0.25,
    the convected updated Lagrangian: every stencil rebuilt at every update), PUL and PSUL the
    paper's incremental forms"""
    return [("TL0", "csph/tlsph hourglass 0"), ("TL", "csph/tlsph"),
            ("UL3", "csph/ulsph update 3"), ("UL20", "csph/ulsph update 20"),
            ("PUL3", "csph/ulsph update 3 gradient incremental hourglass 0"),
            ("PUL20", "csph/ulsph update 20 gradient incremental hourglass 0"),
            ("PSUL3", f"csph/ulsph update 3 gradient incremental eta {eta}"),
            ("PSUL20", f"csph/ulsph update 20 gradient incremental eta {eta}")]


FORMULATIONS = formulations(ETA_3D)
# the default updated Lagrangian (convected) with every stencil rebuilt every 1, 3 and 20 steps
EVERY_STENCIL = [(f"UL{n}", f"csph/ulsph update {n}") for n in (1, 3, 20)]
# the 3-D scenes leave out the paper's standard form, which fails there (hard cases, bar), and
# run its eta form only where it is affordable: fix csph/dt gives it a 4 eta times smaller
# step (its 1-D zig-zag frequency), 4 times at eta = 1
CYLINDER_FORMS = [f for f in FORMULATIONS if f[0] in ("TL0", "TL", "UL3", "UL20", "PSUL3")]
# the performance scene adds the direct form with every row rebuilt (distortion 0), and the
# paper's standard form
PERFORMANCE_FORMS = CYLINDER_FORMS + [
    ("DUL3 d0", "csph/ulsph update 3 gradient direct distortion 0"),
    ("DUL20 d0", "csph/ulsph update 20 gradient direct distortion 0"),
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
