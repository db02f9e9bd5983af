# Solves release the GIL: while a run works in one thread, Python goes on in
# another, and runs in a thread pool give each the answer it gives alone.
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import trainbridge

from conftest import without_wall_times


def test_python_goes_on_while_a_solve_works(quarter_car):
    done = {}

    def work():
        done["run"] = trainbridge.run(quarter_car)
        done["end"] = time.perf_counter()

    worker = threading.Thread(target=work)
    ticks, last = [], 0.0
    worker.start()
    while worker.is_alive():
        t = time.perf_counter()
        if t - last > 1e-4:
            ticks.append(t)
            last = t
    worker.join()
    solve_s = done["run"]["summary"]["wall_time_s"]
    start = done["end"] - solve_s
    assert solve_s > 0.05, "too short a solve to tell"
    # Held for the solve, the GIL would stop this loop from the solve's start to its end.
    during = [t for t in ticks if start < t < done["end"]]
    assert np.diff([start, *during, done["end"]]).max() < 0.25 * solve_s


def test_runs_in_a_thread_pool_are_the_runs_alone(quarter_car):
    speeds = [80, 100, 120, 140]
    scenarios = [trainbridge.read_scenario(quarter_car).updated({"speed_kmh": v}) for v in speeds]
    alone = [without_wall_times(trainbridge.run(s)["summary"]) for s in scenarios]
    with ThreadPoolExecutor(max_workers=2) as pool:
        pooled = [without_wall_times(r["summary"]) for r in pool.map(trainbridge.run, scenarios)]
    assert pooled == alone
