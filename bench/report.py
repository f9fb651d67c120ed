"""Cost figures of a run, and the CSV, markdown and PNG a scene writes."""
import csv
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt    # noqa: E402


def cost(run, simulated_time):
    """wall time of the run loop, per simulated time unit and per particle-step (core time:
    wall x ranks), pair time per particle-step, peak memory"""
    log = run.log
    loop, steps, atoms, procs = log.get("loop"), log.get("steps"), log.get("atoms"), \
        log.get("procs", 1)
    if not loop or not steps or not atoms:
        return dict(steps=steps or 0, ranks=run.ranks, wall_s=math.nan, wall_per_sim_s=math.nan,
                    us_per_particle_step=math.nan, pair_us_per_particle_step=math.nan,
                    peak_rss_mb=run.rss_kb / 1024.0)
    per = 1e6 * procs / (steps * atoms)
    pair = log.get("pair")
    return dict(steps=steps, ranks=procs, wall_s=loop,
                wall_per_sim_s=loop / simulated_time if simulated_time else math.nan,
                us_per_particle_step=loop * per,
                pair_us_per_particle_step=pair * per if pair is not None else math.nan,
                peak_rss_mb=run.rss_kb / 1024.0)


def fmt(value):
    if isinstance(value, float):
        if math.isnan(value):
            return "-"
        return f"{value:.4g}"
    return str(value)


def write_table(out, scene, rows, columns):
    with open(os.path.join(out, f"{scene}.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=columns, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)
    shown = [c for c in columns if c not in ("scene", "ranks", "peak_rss_mb")
             and any(fmt(r[c]) not in ("", "-") for r in rows)]
    with open(os.path.join(out, f"{scene}.md"), "w") as f:
        f.write("| " + " | ".join(shown) + " |\n")
        f.write("|" + "|".join("---" if c in ("formulation", "resolution", "note") else "---:"
                               for c in shown) + "|\n")
        for row in rows:
            f.write("| " + " | ".join(fmt(row[c]).replace("|", "/") for c in shown) + " |\n")


def plot_error_cost(out, scene, rows, title):
    """error against cost per particle-step and per simulated time, a line per formulation"""
    figure, axes = plt.subplots(1, 2, figsize=(12, 4.8))
    labels = []
    for row in rows:
        if row["formulation"] not in labels:
            labels.append(row["formulation"])
    for label in labels:
        mine = [r for r in rows if r["formulation"] == label and isinstance(r["error"], float)
                and r["error"] > 0 and not math.isnan(r["error"])]
        style = "s--" if label.startswith("MACHDYN") else "o-"
        for axis, key in zip(axes, ("us_per_particle_step", "wall_per_sim_s")):
            points = [(r[key], r["error"]) for r in mine
                      if isinstance(r[key], float) and not math.isnan(r[key])]
            if points:
                axis.loglog(*zip(*points), style, label=label)
    axes[0].set_xlabel("wall µs per particle-step (1 core)")
    axes[1].set_xlabel("wall s per simulated s")
    for axis in axes:
        axis.set_ylabel("error")
        axis.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=8)
    figure.suptitle(title + " (points: resolutions; failed runs omitted)")
    figure.tight_layout()
    figure.savefig(os.path.join(out, f"{scene}.png"), dpi=110)
    plt.close(figure)
