"""The scenes of the benchmark suite, by name, and the 1-D bar. The others live beside it:
scenes_convergence.py (plate, cantilever, cylinder), scenes_hard.py (the hard cases with their
pass/fail criteria), scenes_performance.py (cost and memory of the cylinder), scenes_contact.py
(colliding rings, crushed ring, symmetric Taylor impact), scenes_taylor.py
and scenes_flow.py (the opt-in Taylor bar, and the flow round a disc with the simple shear of a
J2 layer), scenes_locking.py (the opt-in
tube and Cook's membrane); scenes_common.py holds what
they share. See doc/benchmarks.md for what
the numbers mean."""
import math

import scenes_contact
import scenes_convergence as convergence_scenes
import scenes_flow
import scenes_hard
import scenes_locking
import scenes_performance
import scenes_taylor
from report import cost
from runner import failure_note
from scenes_common import ETA_1D, MACHDYN, formulations, bar_run, bar_measure, finish_scene

ALL = ["bar", "plate", "cantilever", "cylinder", "hard", "performance", "contact"]
OPTIONAL = ["taylor", "flow", "locking"]    # not run by default: half an hour and more


def run_scene(name, runner, quick, info):
    return {"bar": bar, "plate": convergence_scenes.plate,
            "cantilever": convergence_scenes.cantilever, "cylinder": convergence_scenes.cylinder,
            "hard": scenes_hard.hard_cases, "performance": scenes_performance.performance,
            "taylor": scenes_taylor.taylor, "flow": scenes_flow.flow,
            "contact": scenes_contact.contact,
            "locking": scenes_locking.locking}[name](runner, quick, info)


# ---------------------------------------------------------------- 1-D bar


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
