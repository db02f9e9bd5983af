"""What `trainbridge compare` wrote, as the study shows it for 2C12Z: the
filtered accelerations of the three solvers (Fig. 22a), their amplitude
spectra (Fig. 22b) and the spectrum of the difference between the
interaction solvers and the moving load (Fig. 23). Reads
COMPARE_DIR/compare.json, spectrum_POINT.csv and SOLVER/bridge.csv; writes one PNG.
The load and draw_* functions are shared with paper_figures.py."""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from csv_table import read

MAX_HZ = 35  # spectra are drawn up to here: the accelerations are filtered at 30 Hz


def load(d):
    """compare.json, its spectral point, and spectrum_POINT.csv's header and numbers."""
    with open(d + "/compare.json") as f:
        c = json.load(f)
    point = c["spectral_difference"]["point"]
    sh, s = read(f"{d}/spectrum_{point}.csv")
    return c, point, sh, s


def draw_histories(ax, d, point, solvers, styles=None):
    """Each solver's filtered acceleration at point (d/SOLVER/bridge.csv) against time."""
    for solver in solvers:
        bh, b = read(f"{d}/{solver}/bridge.csv")
        col = bh.index(f"{point}_acceleration_filtered_mps2")
        ax.plot(b[:, 0], b[:, col], **{"lw": 0.6, "label": solver, **(styles or {}).get(solver, {})})
    ax.set_xlabel("time (s)")
    ax.set_ylabel(f"{point} acceleration, 30 Hz (m/s²)")


def spectrum_label(column):
    """A spectrum_POINT.csv column's legend: the solver, or 'B − A' for a difference."""
    return column.replace("_amplitude_mps2", "").replace("_minus_", " − ")


def draw_spectra(ax, sh, s, columns, styles=None):
    """spectrum_POINT.csv's named amplitude columns up to MAX_HZ."""
    keep = s[:, 0] <= MAX_HZ
    for name in columns:
        i = sh.index(name)
        ax.plot(s[keep, 0], s[keep, i], **{"lw": 0.8, "label": spectrum_label(name), **(styles or {}).get(name, {})})
    ax.set_xlabel("frequency (Hz)")


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: tools/plot/compare COMPARE_DIR [OUT.png]")
    d = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else d + "/compare.png"
    c, point, sh, s = load(d)
    fig, ax = plt.subplots(3, 1, figsize=(9, 9))
    draw_histories(ax[0], d, point, c["solvers"])
    amplitudes = [h for h in sh if h.endswith("_amplitude_mps2") and "_minus_" not in h]
    draw_spectra(ax[1], sh, s, amplitudes)
    draw_spectra(ax[2], sh, s, [h for h in sh if "_minus_" in h])
    ax[1].set_ylabel("amplitude (m/s²)")
    ax[2].set_ylabel("amplitude of the difference (m/s²)")
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    fig.savefig(out, dpi=80)
    print("written:", out)


if __name__ == "__main__":
    main()
