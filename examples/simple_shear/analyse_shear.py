#!/usr/bin/python3
"""Measures of in.simple_shear runs: the shear reached, the shear stress over k (mean over
gamma >= 0.5, and its largest departure from 1 there), the change of the layer's height (at the
end, and the largest), the stored (potential) energy at the end over the elastic energy at
yield, and from the final dump (-var final) the spread of the plastic strain across the layer
(the largest row mean over the smallest, 1 in a uniform shear: a band gives more), the
closest and widest row spacing over dx (rows kept as they were numbered), the mean J - 1.
Writes OUT.md and OUT.png (stress and height against gamma).
Usage: analyse_shear.py OUT LABEL=NAME[:COLUMNS:SPACING] ...   (NAME.dat, and NAME.final if it
exists; a layer other than make_layer.py's default 20 columns at 0.002 m gives its own)"""
import math
import os
import sys

import numpy as np

COLUMNS, SPACING = 20, 0.002    # make_layer.py's defaults
WALL_ROWS = 2


def history(name):
    path = name + ".dat"
    return np.loadtxt(path, ndmin=2) if os.path.exists(path) else np.zeros((0, 6))


def row_profile(path, columns):
    """per row of the layer (in order of its initial height): mean plastic strain, mean y"""
    atoms = np.loadtxt(path, skiprows=9, ndmin=2)
    ids, y, strain, jacobian = atoms[:, 0].astype(int) - 1, atoms[:, 3], atoms[:, 4], atoms[:, 5]
    layer = atoms[:, 1] == 1
    rows_total = int(round(len(atoms) / columns))
    row = ids % rows_total
    means = [(strain[row == r].mean(), y[row == r].mean())
             for r in range(WALL_ROWS, rows_total - WALL_ROWS)]
    return np.array(means), jacobian[layer].mean() - 1.0


def summary(name, columns=COLUMNS, spacing=SPACING):
    data = history(name)
    s = dict(shear=math.nan, tau=math.nan, tau_departure=math.nan, height=math.nan,
             height_largest=math.nan, stored=math.nan, strain_spread=math.nan,
             spacing_min=math.nan, spacing_max=math.nan, J=math.nan)
    if len(data) == 0:
        return s
    shear, tau, height = data[:, 1], data[:, 2], data[:, 3]
    flowing = shear >= 0.5
    s.update(shear=shear[-1], height=height[-1], height_largest=height[np.argmax(abs(height))],
             stored=data[-1, 5])
    if flowing.any():
        s.update(tau=tau[flowing].mean(), tau_departure=np.max(abs(tau[flowing] - 1.0)))
    if os.path.exists(name + ".final"):
        rows, jacobian = row_profile(name + ".final", columns)
        gaps = np.diff(rows[:, 1]) / spacing
        s.update(strain_spread=rows[:, 0].max() / max(rows[:, 0].min(), 1e-12),
                 spacing_min=gaps.min(), spacing_max=gaps.max(), J=jacobian)
    return s


def run_spec(name):
    """NAME[:COLUMNS:SPACING] -> (NAME, columns, spacing)"""
    parts = name.split(":")
    if len(parts) == 3:
        return parts[0], int(parts[1]), float(parts[2])
    return name, COLUMNS, SPACING


def shown(value, form):
    """a value as the table writes it: "-" where a run left none (it failed first)"""
    return "-" if math.isnan(value) else format(value, form)


def write(out, runs):
    lines = ["| run | shear reached | tau / k (mean, gamma >= 0.5) | largest departure | "
             "height change, end | largest | stored energy / yield's, end | plastic strain, "
             "largest row / smallest | row spacing / dx, closest - widest | mean J - 1 |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for label, name in runs:
        s = summary(*run_spec(name))
        spacing = ("-" if math.isnan(s["spacing_min"])
                   else f"{s['spacing_min']:.2f} - {s['spacing_max']:.2f}")
        lines.append(f"| {label} | {shown(s['shear'], '.2f')} | {shown(s['tau'], '.3f')} | "
                     f"{shown(s['tau_departure'], '.3f')} | "
                     f"{shown(100 * s['height'], '+.2f')} % | "
                     f"{shown(100 * s['height_largest'], '+.2f')} % | "
                     f"{shown(s['stored'], '.2f')} | "
                     f"{shown(s['strain_spread'], '.3g')} | {spacing} | {shown(s['J'], '+.1e')} |")
    with open(out + ".md", "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


def plot(out, runs):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (stress, height) = plt.subplots(1, 2, figsize=(10, 4))
    for label, name in runs:
        data = history(run_spec(name)[0])
        if len(data):
            stress.plot(data[:, 1], data[:, 2], lw=0.8, label=label)
            height.plot(data[:, 1], 100 * data[:, 3], lw=0.8, label=label)
    stress.axhline(1.0, color="k", lw=0.5)
    stress.set(xlabel="shear gamma", ylabel="shear stress / k", ylim=(0.0, 2.0))
    height.set(xlabel="shear gamma", ylabel="height change (%)")
    height.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out + ".png", dpi=120)


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    runs = [arg.split("=", 1) for arg in sys.argv[2:]]
    write(sys.argv[1], runs)
    plot(sys.argv[1], runs)


if __name__ == "__main__":
    main()
