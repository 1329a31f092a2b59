#!/usr/bin/env python3
"""The convergence of the loosely-timed mode in its quantum (docs/performance.md).

Reads the results.csv of sweeps/quantum.json and prints, per scene and quantum, the largest
relative difference over the algorithms of the simulated frame time and of the DRAM bytes
from the run with the smallest quantum (one core clock), then the largest quantum within
1% of it on every scene. Usage: scripts/quantum_table.py out/quantum/results.csv
"""
import csv
import json
import os
import sys
from collections import defaultdict


def main(path):
    rows = [r for r in csv.DictReader(open(path)) if r["status"] == "done"]
    runs = defaultdict(dict)  # (scene, algorithm) -> quantum -> (time, bytes)
    for r in rows:
        time = sum(float(r[k]) for k in ("simulated_time.prepass", "simulated_time.shadow",
                                          "simulated_time.lighting"))
        runs[(r["scene"], r["algorithm"])][float(r["pipeline.quantum_ns"])] = (
            time, float(r["memory.dram.bytes"]))
    quanta = sorted({q for by_q in runs.values() for q in by_q})
    reference = quanta[0]
    scenes = sorted({s for s, _ in runs})
    worst = defaultdict(lambda: [0.0, 0.0])  # (scene, quantum) -> [time, bytes]
    for (scene, _), by_q in runs.items():
        ref_time, ref_bytes = by_q[reference]
        for q, (time, nbytes) in by_q.items():
            w = worst[(scene, q)]
            w[0] = max(w[0], abs(time - ref_time) / ref_time if ref_time else 0.0)
            w[1] = max(w[1], abs(nbytes - ref_bytes) / ref_bytes if ref_bytes else 0.0)
    print("| scene | " + " | ".join(f"{q:g} ns" for q in quanta[1:]) + " |")
    print("|---|" + "---|" * (len(quanta) - 1))
    for scene in scenes:
        cells = [f"{100 * worst[(scene, q)][0]:.2f}% / {100 * worst[(scene, q)][1]:.2f}%"
                 for q in quanta[1:]]
        print(f"| {scene} | " + " | ".join(cells) + " |")
    # Each point's own wall time (point.json), summed per quantum.
    points = os.path.join(os.path.dirname(path), "points")
    seconds = defaultdict(float)
    for point, quantum in {(r["id"], float(r["pipeline.quantum_ns"])) for r in rows}:
        with open(os.path.join(points, point, "point.json")) as f:
            seconds[quantum] += json.load(f)["seconds"]
    print("| wall time, all scenes | " + " | ".join(f"{seconds[q]:.1f} s" for q in quanta[1:]) +
          " |")
    print(f"\n(one core clock, {reference:g} ns: {seconds[reference]:.1f} s)")
    within = [q for q in quanta
              if all(max(worst[(s, q)]) <= 0.01 for s in scenes)]
    print(f"\nlargest quantum within 1% of {reference:g} ns on every scene: {max(within):g} ns")


if __name__ == "__main__":
    main(sys.argv[1])
