"""The time histories of a `trainbridge run` as the study shows them: the
displacement at a mid-span sensor (Fig. 15), the accelerations filtered at
30 Hz (Figs. 16a, 17a) and the car bodies' vertical accelerations (Fig. 18).
Reads RUN_DIR/bridge.csv and vehicles.csv; writes one PNG.
The draw_* functions are shared with paper_figures.py."""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from csv_table import read


def columns(header, suffix):
    """The indices of the columns whose names end in suffix."""
    return [i for i, h in enumerate(header) if h.endswith(suffix)]


def _draw(ax, t, table, header, cols, scale, ylabel, style):
    for i in cols:
        ax.plot(t, scale * table[:, i], **{"label": header[i].split("_")[0], **style})
    ax.set_ylabel(ylabel)


def draw_displacements(ax, bh, b, cols, **style):
    """bridge.csv's displacement columns cols, in mm, against time."""
    _draw(ax, b[:, 0], b, bh, cols, 1e3, "displacement (mm)", {"lw": 0.8, **style})


def draw_filtered(ax, bh, b, cols, **style):
    """bridge.csv's filtered acceleration columns cols against time."""
    _draw(ax, b[:, 0], b, bh, cols, 1.0, "acceleration, 30 Hz low-pass (m/s²)", {"lw": 0.6, **style})


def draw_carbodies(ax, vh, v, cols, **style):
    """vehicles.csv's car-body acceleration columns cols against time."""
    _draw(ax, v[:, 0], v, vh, cols, 1.0, "car-body vertical acceleration (m/s²)", {"lw": 0.6, **style})


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: tools/plot/run RUN_DIR [OUT.png]")
    run = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else run + "/run.png"
    bh, b = read(run + "/bridge.csv")
    vh, v = read(run + "/vehicles.csv")
    fig, ax = plt.subplots(3, 1, figsize=(9, 9), sharex=True)
    draw_displacements(ax[0], bh, b, columns(bh, "_displacement_m"))
    draw_filtered(ax[1], bh, b, columns(bh, "_acceleration_filtered_mps2"))
    draw_carbodies(ax[2], vh, v, columns(vh, "_carbody_vertical_acceleration_mps2"))
    ax[2].set_xlabel("time (s)")
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=7, ncol=5, loc="upper right")
    fig.tight_layout()
    fig.savefig(out, dpi=80)
    print("written:", out)


if __name__ == "__main__":
    main()
