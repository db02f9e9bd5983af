"""Runs of the default job at several speeds from Python, one after another
or in a thread pool: what the released GIL buys (tools/bench/python_threads).
usage: python_threads.py serial|pool CACHE_DIR SPEED..."""
import sys
from concurrent.futures import ThreadPoolExecutor

import trainbridge

how, cache, speeds = sys.argv[1], sys.argv[2], [float(v) for v in sys.argv[3:]]
base = trainbridge.read_scenario().updated({"cache_dir": cache})
jobs = [base.updated({"speed_kmh": v}) for v in speeds]
if how == "serial":
    runs = [trainbridge.run(j) for j in jobs]
else:
    with ThreadPoolExecutor(max_workers=2) as pool:
        runs = list(pool.map(trainbridge.run, jobs))
print(" ".join(f"{r['summary']['points']['2B08Z']['max_abs_displacement_m']:.6e}" for r in runs))
