"""What `trainbridge compare` wrote, as the study shows it for 2C12Z: the
filtered accelerations of the three solvers (Fig. 22a), their amplitude
spectra (Fig. 22b) and the spectrum of the difference between the
interaction solvers and the moving load (Fig. 23). Reads
COMPARE_DIR/compare.json, spectrum_POINT.csv and SOLVER/bridge.csv; writes one PNG."""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from csv_table import read


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: tools/plot/compare COMPARE_DIR [OUT.png]")
    d = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else d + "/compare.png"
    with open(d + "/compare.json") as f:
        c = json.load(f)
    point = c["spectral_difference"]["point"]
    sh, s = read(f"{d}/spectrum_{point}.csv")
    fig, ax = plt.subplots(3, 1, figsize=(9, 9))
    for solver in c["solvers"]:
        bh, b = read(f"{d}/{solver}/bridge.csv")
        col = bh.index(f"{point}_acceleration_filtered_mps2")
        ax[0].plot(b[:, 0], b[:, col], lw=0.6, label=solver)
    ax[0].set_xlabel("time (s)")
    ax[0].set_ylabel(f"{point} acceleration, 30 Hz (m/s²)")
    keep = s[:, 0] <= 35
    for i, h in enumerate(sh):
        if h.endswith("_amplitude_mps2") and "_minus_" not in h:
            ax[1].plot(s[keep, 0], s[keep, i], lw=0.8, label=h.replace("_amplitude_mps2", ""))
        elif "_minus_" in h:
            ax[2].plot(s[keep, 0], s[keep, i], lw=0.8, label=h.replace("_amplitude_mps2", "").replace("_minus_", " − "))
    ax[1].set_ylabel("amplitude (m/s²)")
    ax[2].set_ylabel("amplitude of the difference (m/s²)")
    for a in ax[1:]:
        a.set_xlabel("frequency (Hz)")
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    fig.savefig(out, dpi=80)
    print("written:", out)


if __name__ == "__main__":
    main()
