#!/usr/bin/python3
"""Period, amplitude ratio, energy drift and zero-energy-mode indicator of plate runs
(<name>.tip.dat of in.plate2d), against thin-plate theory and the first run (the reference,
normally csph/tlsph hourglass 0); writes <out>.md and <out>.png.
Usage: analyse_plate.py OUT LABEL=FILE [LABEL=FILE ...]"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bench"))
import csph_metrics as metrics    # noqa: E402

THEORY = 0.254060634858425    # s, thin-plate period printed by in.plate2d


def summary(path):
    series = metrics.read_series(path)
    t, uy = series["v_t"], series["v_uy"]
    return dict(period=metrics.period(t, uy), ratio=metrics.amplitude_ratio(t, uy),
                first=metrics.amplitudes(t, uy)[0], drift=metrics.drift(series["v_etotal"]),
                mode_ave=float(series["c_mode_ave"].max()),
                mode_max=float(series["c_mode_max"].max()), end=float(t[-1]), t=t, uy=uy)


def main():
    out, runs = sys.argv[1], [a.split("=", 1) for a in sys.argv[2:]]
    results = [(label, summary(path)) for label, path in runs]
    reference = results[0][1]["period"]
    lines = ["| run | end (s) | period (s) | vs theory | vs first row | first amplitude (m) | "
             "last/first | energy drift | mode mean / max |", "|---|" + "---:|" * 8]
    for label, r in results:
        lines.append(f"| {label} | {r['end']:.3f} | {r['period']:.5f} | "
                     f"{r['period'] / THEORY - 1:+.2%} | {r['period'] / reference - 1:+.2%} | "
                     f"{r['first']:.5f} | {r['ratio']:.4f} | {r['drift']:.2e} | "
                     f"{r['mode_ave']:.4f} / {r['mode_max']:.3f} |")
    open(out + ".md", "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(9, 4))
    for label, r in results:
        ax.plot(r["t"], r["uy"], label=label, lw=1)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("tip displacement u_y (m)")
    ax.set_title(f"Oscillating plate, thin-plate period {THEORY:.4f} s")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out + ".png", dpi=110)


if __name__ == "__main__":
    main()
