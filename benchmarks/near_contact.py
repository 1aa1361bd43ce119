"""Near-contact planning times: the README's Python example (planar2, one block) with goals that slide along it.

For each planner, goal (-2.0, 1.0 + 0.05 i) for i in 0..9 from start (0.5, 0.3), each planned once to warm the scene
and then 5 times; prints the median total time and the median of each phase (time_ms) over all of them, and the
checker's share. Run with PYTHONPATH=build/python.
"""
import statistics
import sys

import numpy as np

import c2g


def main():
    img = np.full((256, 256), 255, np.uint8)
    img[100:140, 200:230] = 0
    scene = c2g.Scene("planar2", img)
    planners = sys.argv[1:] or ["c2g", "astar", "rrtconnect"]
    for planner in planners:
        totals, phases, oks = [], {}, 0
        for i in range(10):
            goal = [-2.0, 1.0 + 0.05 * i]
            scene.plan([0.5, 0.3], goal, planner=planner)  # warm
            for _ in range(5):
                r = scene.plan([0.5, 0.3], goal, planner=planner)
                oks += r.status == "ok"
                totals.append(r.time_ms["total"])
                for k, v in r.time_ms.items():
                    phases.setdefault(k, []).append(v)
        parts = ", ".join(f"{k} {statistics.median(v):.3f}" for k, v in sorted(phases.items()) if k != "total")
        print(f"{planner:12s} median {statistics.median(totals):.3f} ms  p90 {np.percentile(totals, 90):.3f} ms  "
              f"ok {oks}/{len(totals)}  ({parts})")


if __name__ == "__main__":
    main()
