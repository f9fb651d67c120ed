#!/usr/bin/python3
"""Plot omega(k) along the zone's path from the CSVs of csph_dispersion --csv: one panel per
lattice, every form in its colour, the continuum dashed.
Usage: plot_dispersion.py <csv directory> [lattice ...]   (writes dispersion_<lattice>.png)"""
import csv
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt    # noqa: E402

COLOURS = {"TL0": "tab:red", "TL": "tab:blue", "continuum": "k"}


def read(path):
    forms = {}
    for row in csv.DictReader(open(path)):
        form = forms.setdefault(row["form"], {"s": [], "labels": [], "omega": []})
        form["s"].append(float(row["distance"]))
        form["omega"].append([float(row[key]) for key in row if key.startswith("omega")])
        if row["label"]:
            form["labels"].append((float(row["distance"]), row["label"].replace("G", "Γ")))
    return forms


def plot(folder, lattice):
    forms = read(os.path.join(folder, f"dispersion_{lattice}.csv"))
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for name, form in forms.items():
        colour = COLOURS.get(name, "tab:green")
        style = "--" if name == "continuum" else "-"
        branches = list(zip(*form["omega"]))
        for b, branch in enumerate(branches):
            ax.plot(form["s"], branch, style, color=colour, lw=1.2 if style == "-" else 0.8,
                    label=name if b == 0 else None)
    ticks = forms["TL0"]["labels"]
    ax.set_xticks([t for t, _ in ticks], [label for _, label in ticks])
    for t, _ in ticks:
        ax.axvline(t, color="0.8", lw=0.5)
    ax.set_xlim(0, ticks[-1][0])
    ax.set_ylim(0, None)
    ax.set_ylabel("ω (c_P / spacing)")
    ax.set_title(f"CSPH dispersion, {lattice} lattice, support 2 spacings")
    ax.legend(fontsize=8)
    out = os.path.join(folder, f"dispersion_{lattice}.png")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    lattices = sys.argv[2:] or ["line", "square", "hexagonal", "cubic", "fcc"]
    for name in lattices:
        plot(sys.argv[1], name)
