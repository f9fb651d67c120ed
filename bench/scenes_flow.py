"""The flow-round scene of the benchmark suite (opt-in: --scenes flow, about 1.5 hours on two
cores): a rigid disc pulled 3.25 D through the plane-strain J2 block of examples/flow_round.
The default csph/ulsph (the convected form, every stencil rebuilt every 20 steps) at D/dx = 10,
14 and 20, csph/tlsph at 10 (it fails), and MACHDYN's smd/tlsph with its reference update and
smd/ulsph (artificial viscosity Q1 = 0 and 1) on the same particles. It reports the drag N
over the last D against Randolph & Houlsby's 6 + pi, the energy balance, the travel each run
reached and its cost. Beside it, the simple shear of examples/simple_shear (a J2 layer sheared
to gamma = 6 between two walls, the top one free along y): the shear stress against k and the
change of the layer's height, the smallest case of unbounded plastic flow."""
import importlib.util
import os

from report import cost, write_table
from runner import Run, here, example, failure_note

RESOLUTIONS = [10, 14, 20]
COLUMNS = ["scene", "formulation", "resolution", "particles", "steps", "ranks", "wall_s",
           "us_per_particle_step", "travel", "N", "N_spread", "N_error", "energy_balance",
           "rebuilt", "note"]


SHEAR_RUNS = [("csph/tlsph", "csph/tlsph"), ("UL update 20", "csph/ulsph update 20"),
              ("UL update 3", "csph/ulsph update 3"),
              ("UL update 20 memory none", "csph/ulsph update 20 memory none"),
              ("UL update 20 hourglass/yield 0.1", "csph/ulsph update 20 hourglass/yield 0.1")]
SHEAR_COLUMNS = ["scene", "formulation", "particles", "steps", "wall_s", "shear", "tau",
                 "tau_departure", "height", "stored", "strain_spread", "spacing_min",
                 "spacing_max", "rebuilt", "note"]


def analysis(folder="flow_round", name="analyse_flow"):
    """an example's analysis script (examples/flow_round/analyse_flow.py by default): the
    measures its README quotes"""
    path = example(folder, f"{name}.py")
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def block(runner, n, style):
    return runner.body(f"flow_{n}_{style}.data", "--resolution", str(n), "--style", style,
                       generator=("flow_round", "make_block.py"))


def flow_run(runner, label, n, pair=None, machdyn=None, dump_every="0"):
    """a CSPH run with pair style `pair`, or MACHDYN's smd/<style> with artificial viscosity Q1,
    machdyn = (style, Q1); a dump every dump_every seconds of simulated time"""
    name = f"flow_{label.replace(' ', '_').replace('/', '_').replace('=', '')}_{n}"
    if machdyn is None:
        args = ["-in", example("flow_round", "in.flow_round"), "-var", "pair", pair,
                "-var", "data", block(runner, n, "csph")]
    else:
        args = ["-in", here("in.machdyn_flow_round"), "-var", "style", machdyn[0], "-var", "q1",
                machdyn[1], "-var", "data", block(runner, n, "smd")]
    run = Run(name, args + ["-var", "nd", str(n), "-var", "shared",
                            example("flow_round", "flow_round.shared"), "-var", "out", name,
                            "-var", "dump_every", dump_every])
    run.label, run.resolution = label, n
    return run


def shear_run(runner, label, pair, gamma):
    name = "shear_" + label.replace(" ", "_").replace("/", "_")
    data = runner.body("shear_layer.data", generator=("simple_shear", "make_layer.py"))
    run = Run(name, ["-in", example("simple_shear", "in.simple_shear"), "-var", "data", data,
                     "-var", "pair", pair, "-var", "gamma", str(gamma), "-var", "out", name,
                     "-var", "final", name + ".final"])
    run.label = label
    return run


def shear_rows(runner, runs):
    measures = analysis("simple_shear", "analyse_shear")
    rows = []
    for run in runs:
        s = measures.summary(runner.path(run.name))
        updates = run.log.get("updates") or {}
        rows.append(dict(cost(run, float("nan")), scene="shear", formulation=run.label,
                         particles=run.log.get("atoms"), shear=s["shear"], tau=s["tau"],
                         tau_departure=s["tau_departure"], height=s["height"], stored=s["stored"],
                         strain_spread=s["strain_spread"], spacing_min=s["spacing_min"],
                         spacing_max=s["spacing_max"], rebuilt=updates.get("rebuilt", ""),
                         note=failure_note(run)))
    write_table(runner.out, "shear", rows, SHEAR_COLUMNS)
    measures.plot(os.path.join(runner.out, "shear"),
                  [(run.label, runner.path(run.name)) for run in runs])
    return ["### Simple shear of a J2 layer (examples/simple_shear)", "",
            "20 x 20 particles, G/k = 100, nu = 0.49, periodic along x, the top wall driven "
            "along x and free along y. tau = the mean shear stress over k for gamma >= 0.5 "
            "(exact: 1), tau_departure its largest departure from 1 there; height = the change "
            "of the distance between the walls at the end (exact: 0); stored = the potential "
            "energy (strain and hourglass) at the end over k^2 / (2 G) times the particles' "
            "area (at most about 1 in a steady flow); strain_spread = the "
            "largest row mean of the plastic strain over the smallest (1 in a uniform shear); "
            "spacing = the closest and widest row spacing over dx at the end. shear.png: "
            "stress and height against gamma.", "",
            open(os.path.join(runner.out, "shear.md")).read().strip()]


def flow(runner, quick, info):
    sizes = RESOLUTIONS[:1] if quick else RESOLUTIONS
    # the finest first: it takes as long as all the others together, on the other worker
    finest = flow_run(runner, "UL", sizes[-1], "csph/ulsph update 20", dump_every="0.02")
    total = flow_run(runner, "TL", sizes[0], "csph/tlsph", dump_every="0.005")
    runs = [finest] + [flow_run(runner, "UL", n, "csph/ulsph update 20")
                       for n in reversed(sizes[:-1])]
    runs += [total, flow_run(runner, "MACHDYN tlsph", sizes[0], machdyn=("tlsph", "0.0"))]
    runs += [flow_run(runner, f"MACHDYN ulsph Q1={q1}", sizes[0], machdyn=("ulsph", q1))
             for q1 in ("0.0", "1.0")]
    shears = [shear_run(runner, label, pair, 3.0 if quick else 6.0) for label, pair in SHEAR_RUNS]
    runner.execute(runs + shears)
    measures = analysis()
    rows = []
    for run in runs:
        s = measures.summary(runner.path(run.name))
        updates = run.log.get("updates") or {}
        rows.append(dict(cost(run, float("nan")), scene="flow", formulation=run.label,
                         resolution=f"D/dx = {run.resolution}", particles=run.log.get("atoms"),
                         travel=s["travel"], N=s["N"], N_spread=s["spread"], N_error=s["error"],
                         energy_balance=s["balance"], rebuilt=updates.get("rebuilt", ""),
                         note=failure_note(run)))
    write_table(runner.out, "flow", rows, COLUMNS)
    labelled = [(f"{run.label} D/dx = {run.resolution}", runner.path(run.name)) for run in runs]
    measures.plot_history(labelled, os.path.join(runner.out, "flow"))
    measures.plot_snapshots(runner.path(finest.name),
                            out=os.path.join(runner.out, "flow_snapshots.png"))
    measures.plot_snapshots(runner.path(total.name),
                            out=os.path.join(runner.out, "flow_tl_snapshots.png"))
    return ["## Flow round a rigid disc (plane-strain J2, smooth; --scenes flow)", "",
            "examples/flow_round: G/k = 100, nu = 0.49, 10 D x 10 D block confined to 8 k, disc "
            "pulled 3.25 D at rho V^2 / k = 0.01. N = F / (k D) over the last D of travel "
            "against 6 + pi = 9.14 (Randolph & Houlsby 1984); energy balance = (change of "
            "kinetic + potential + plastic work - work of the disc) / work of the disc since the "
            "disc started; rebuilt = rows rebuilt by the updates. The cost columns come from runs "
            "that share the cores (doc/benchmarks.md has a dedicated cost measurement). "
            "flow.png: N against travel; flow_snapshots.png: the finest UL coloured by plastic "
            "strain; flow_tl_snapshots.png: TL up to its failure.", "",
            open(os.path.join(runner.out, "flow.md")).read().strip(), "",
            *shear_rows(runner, shears)]
