#!/usr/bin/env python3
"""Mode shapes at the deck's sensors, in the manner of the study's Figs. 8-9:
each mode's vertical displacement at the sensors SGNNZ (span S, 1 to 9,
girder A, B or C, section NN of 15, bearing to bearing: the study's names)
drawn as a wireframe over the spans it moves, each mode scaled to its
largest value.

usage: mode_shapes.py MODAL.json [OUT.png] [--modes 1,2,3,4] [--spans 1-3]
MODAL.json is the modal file of bridge-modes -o. Needs Debian's
python3-matplotlib and python3-numpy (tools/plot/mode_shapes installs them).
"""
import argparse
import json
import re

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
parser.add_argument("modal")
parser.add_argument("out", nargs="?")
parser.add_argument("--modes", default="1,2,3,4", help="mode numbers, from 1 (default 1,2,3,4)")
parser.add_argument("--spans", default="1-3",
                    help="the spans drawn, FIRST-LAST (default 1-3, the study's instrumented spans; "
                         "those the bridge has)")
args = parser.parse_args()
modal = json.load(open(args.modal))
modes = [int(m) for m in args.modes.split(",")]
out = args.out or args.modal.rsplit(".", 1)[0] + "_shapes.png"

sensor = re.compile(r"^(\d)([ABC])(\d\d)Z$")
rows = {}  # (span, girder, section) -> row
for o in modal["outputs"]:
    m = sensor.match(o["name"])
    if m and o["quantity"] == "displacement":
        rows[int(m[1]), m[2], int(m[3])] = np.array(o["row"])
if not rows:
    raise SystemExit(f"{args.modal}: no deck sensors (names like 2B08Z) among its outputs")
count = len(modal["modes"])
bad = [m for m in modes if not 1 <= m <= count]
if bad:
    raise SystemExit(f"--modes {args.modes}: the file has modes 1 to {count}")
first, last = (int(v) for v in args.spans.split("-"))
spans = sorted({s for s, _, _ in rows if first <= s <= last})
if not spans:
    raise SystemExit(f"--spans {args.spans}: the bridge's sensors are on spans {sorted({s for s, _, _ in rows})}")
rows = {key: row for key, row in rows.items() if key[0] in spans}
sections = sorted({n for _, _, n in rows})
girder_y = {"A": 1.0, "B": 0.0, "C": -1.0}  # webs at y = +s, 0, -s

fig = plt.figure(figsize=(4.5 * len(modes), 3.2))
for i, k in enumerate(modes):
    ax = fig.add_subplot(1, len(modes), i + 1, projection="3d")
    values = {key: row[k - 1] for key, row in rows.items()}
    scale = max(abs(v) for v in values.values()) or 1.0
    for g, y in girder_y.items():
        for s in spans:
            line = [(s - 1 + (n - 1) / (len(sections) - 1), values[s, g, n] / scale) for n in sections
                    if (s, g, n) in values]
            if line:
                x, z = zip(*line)
                ax.plot(x, [y] * len(x), [0] * len(x), color="0.8", lw=0.8)
                ax.plot(x, [y] * len(x), z, color="tab:blue", lw=1.4)
    for s in spans:  # the sections across the girders, at each sensor row
        for n in sections:
            pts = [(girder_y[g], values[s, g, n] / scale) for g in "ABC" if (s, g, n) in values]
            if len(pts) > 1:
                y, z = zip(*pts)
                ax.plot([s - 1 + (n - 1) / (len(sections) - 1)] * len(y), y, z, color="tab:blue", lw=0.6)
    m = modal["modes"][k - 1]
    ax.set_title(f"mode {k}: {m['frequency_hz']:.2f} Hz\n{m['description']}", fontsize=9)
    ax.set_xlabel("span", labelpad=8)
    ax.set_xticks([s - 0.5 for s in spans])
    ax.set_xticklabels([str(s) for s in spans])
    ax.set_yticks([])
    ax.set_zticks([])
    ax.set_zlim(-1.2, 1.2)
    ax.set_box_aspect((2.5 * len(spans), 1.2, 1.2))
    ax.view_init(elev=25, azim=-60)
fig.suptitle(f"{modal['name']}: vertical mode shapes at the deck's sensors (each scaled to 1)")
fig.subplots_adjust(left=0, right=1, top=0.82, wspace=0)
fig.savefig(out, dpi=120, bbox_inches="tight")
print(out)
