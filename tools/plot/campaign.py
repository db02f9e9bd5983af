"""What `trainbridge campaign` wrote, for each bridge (one PNG each): (a) the
peak deck acceleration at the first output point against the speed, one
line per train, their envelope and the limit; (b) the envelope at every
output point; (c) the peak displacement at the first point per train, with
each train's static influence-line peak dashed (their ratio is 1 + phi'_dyn).
Reads CAMPAIGN_DIR/campaign.json and cases.csv."""
import csv
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main(d, out=None):
    with open(d + "/campaign.json") as f:
        summary = json.load(f)
    with open(d + "/cases.csv") as f:
        cases = [r for r in csv.DictReader(f) if r["status"] == "ok"]
    for b in summary["bridges"]:
        rows = [r for r in cases if r["bridge"] == b["name"]]
        points = list(b["points"])
        field = b["limits"]["deck_acceleration_checked_on"]
        limit = b["limits"]["deck_acceleration_mps2"]
        trains = list(dict.fromkeys(r["train"] for r in rows))
        fig, ax = plt.subplots(3, 1, figsize=(8, 11))

        def series(train, column):
            s = [(float(r["speed_kmh"]), float(r[column])) for r in rows if r["train"] == train]
            return [v for v, _ in s], [y for _, y in s]

        def envelope(column):
            peaks = {}
            for r in rows:
                v = float(r["speed_kmh"])
                peaks[v] = max(peaks.get(v, 0), float(r[column]))
            speeds = sorted(peaks)
            return speeds, [peaks[v] for v in speeds]

        first = points[0]
        for t in trains:
            ax[0].plot(*series(t, f"{first}_{field}"), lw=0.9, label=t)
        ax[0].plot(*envelope(f"{first}_{field}"), "k", lw=2, label="envelope")
        ax[0].axhline(limit, color="r", ls="--", label=f"limit {limit:g} m/s² ({b['track']})")
        g = b["governing"]
        if g:
            ax[0].set_title(f"{b['name']}: governing {g['train']} at {g['speed_kmh']:g} km/h, "
                            f"{g['value']:.3g} m/s² at {g['point']} ({100 * g['utilisation']:.0f}%)", fontsize=9)
        ax[0].set_ylabel(f"{first} peak acceleration (m/s²)")
        ax[0].legend(fontsize=7, ncol=3)
        for p in points:
            ax[1].plot(*envelope(f"{p}_{field}"), lw=1.2, label=p)
        ax[1].axhline(limit, color="r", ls="--")
        ax[1].set_ylabel("envelope of peak acceleration (m/s²)")
        ax[1].legend(fontsize=7)
        for k, t in enumerate(trains):
            v, y = series(t, f"{first}_max_abs_displacement_m")
            line, = ax[2].plot(v, [1e3 * x for x in y], lw=0.9, label=t)
            stat = b["points"][first]["trains"].get(t, {}).get("max_abs_static_displacement_m")
            if stat:
                ax[2].axhline(1e3 * stat, color=line.get_color(), ls=":", lw=0.8)
        ax[2].set_ylabel(f"{first} peak displacement (mm); static dotted")
        ax[2].legend(fontsize=7, ncol=3)
        for a in ax:
            a.set_xlabel("speed (km/h)")
            a.grid(alpha=0.3)
        fig.suptitle(f"{summary['campaign']}: {b['modes']} modes, damping {100 * b['damping_ratio']:.3g}%"
                     if isinstance(b["damping_ratio"], float) else summary["campaign"], fontsize=10)
        fig.tight_layout()
        path = out if out and len(summary["bridges"]) == 1 else f"{d}/campaign_{b['name']}.png"
        fig.savefig(path, dpi=110)
        print(path)


if __name__ == "__main__":
    main(*sys.argv[1:3])
