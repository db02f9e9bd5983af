"""The one-third-octave band RMS spectra of a run (RUN_DIR/third_octave.csv):
the bridge's accelerations at its points, as the study's Figs. 16c, 17c and
22c, and the vertical and lateral floor accelerations of the first vehicle
and of the vehicle with the largest vertical floor RMS. Writes one PNG.
bars and band_axes are shared with paper_figures.py."""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from csv_table import read


def bars(ax, f, rms, label, **style):
    """Band RMS as steps over the bands (edges at the centre times 10^(+-1/20))."""
    edges = np.append(f * 10 ** -0.05, f[-1] * 10 ** 0.05)
    ax.stairs(rms, edges, label=label, **style)


def band_axes(a):
    """A log band-centre axis, band RMS on the other, grid and legend."""
    a.set_xscale("log")
    a.set_xlabel("one-third-octave band centre (Hz)")
    a.set_ylabel("band RMS (m/s²)")
    a.grid(True, which="both", lw=0.3)
    a.legend(fontsize=8)


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: tools/plot/third_octave RUN_DIR [OUT.png]")
    run = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else run + "/third_octave.png"
    h, d = read(run + "/third_octave.csv")
    f = d[:, 0]
    bridge = [i for i, n in enumerate(h) if i > 0 and "_floor_" not in n]
    floors = [i for i, n in enumerate(h) if "_floor_centre_" in n]
    fig, ax = plt.subplots(2, 1, figsize=(9, 8))
    for i in bridge:
        bars(ax[0], f, d[:, i], h[i].replace("_acceleration_mps2", ""))
    ax[0].set_title("bridge accelerations (Figs. 16c, 17c, 22c)")
    if floors:
        vertical = [i for i in floors if "_vertical_" in h[i]]
        worst = max(vertical, key=lambda i: np.sqrt(np.sum(d[:, i] ** 2)))
        lateral = {h[i].replace("_vertical_", "_lateral_") for i in (vertical[0], worst)}
        for i in sorted({vertical[0], worst} | {h.index(n) for n in lateral if n in h}):
            bars(ax[1], f, d[:, i], h[i].replace("_acceleration_mps2", ""))
        ax[1].set_title("floor centre accelerations")
    for a in ax:
        band_axes(a)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(out)


if __name__ == "__main__":
    main()
