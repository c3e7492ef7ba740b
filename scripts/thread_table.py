#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""1 against 2 OpenMP threads for a cold `ghpf plan`, idle and beside a busy loop (issue 20).

Each run is a whole process (load, solve, trace; wall time measured here, the solve's own time
from --json). Configurations, interleaved run by run so that a change of the machine's load
hits all of them alike:
  1      OMP_NUM_THREADS=1
  2      OMP_NUM_THREADS=2 (explicit: the solve's thread guard keeps it)
  auto   OMP_NUM_THREADS unset: the default (the guard decides; without one it is 2 threads)
  BASE:auto  the same with a second binary (--baseline, e.g. main's build before the guard)
under two loads: `idle` (whatever else the machine runs; /proc/loadavg is recorded) and `yes`
(one `yes > /dev/null` started here beside every run). Maps: MovingAI random512-10-0 as it is
(512^2) and upscaled by nearest neighbour to 1000^2 and 2000^2, written as .npy into OUT.

    /usr/bin/python3 scripts/thread_table.py --ghpf build/release/apps/ghpf \
        [--baseline /path/to/old/ghpf] [--runs 5] [--sizes 256,512,1000,2000] --out out/threads
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time

import numpy as np

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
DATA = os.path.normpath(os.path.join(ROOT, "..", "shared", "data"))
if not os.path.isdir(DATA):
    DATA = "/work/shared/data"


def movingai_free(path):
    with open(path) as f:
        lines = f.read().splitlines()
    k = lines.index("map")
    rows = lines[k + 1:]
    # MovingAI rows run north to south; .npy row 0 is south.
    grid = np.array([[c in ".GS" for c in r] for r in rows if r], dtype=bool)[::-1]
    return grid.astype(float)


def make_map(out, n):
    fname = os.path.join(out, f"random_{n}.npy")
    if os.path.exists(fname):
        return fname
    base = movingai_free(os.path.join(DATA, "movingai/maps/random/random512-10-0.map"))
    idx = (np.arange(n) * base.shape[0]) // n
    p = base[np.ix_(idx, idx)].copy()
    # Start and goal rooms in opposite corners, so that every size has the same problem.
    m = max(3, n // 100)
    p[:m, :m] = 1.0
    p[-m:, -m:] = 1.0
    np.save(fname, p)
    return fname


def run(exe, npy, n, threads):
    env = dict(os.environ)
    env.pop("OMP_NUM_THREADS", None)
    if threads != "auto":
        env["OMP_NUM_THREADS"] = threads
    m = max(3, n // 100)
    cmd = [exe, "plan", "--map", npy, "--start-cell", f"{m // 2},{m // 2}",
           "--goal-cell", f"{n - 1 - m // 2},{n - 1 - m // 2}", "--json"]
    t0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)}: exit {p.returncode}: {p.stderr.strip()}")
    s = json.loads(p.stdout.strip().splitlines()[-1])
    return {"wall_s": wall, "solve_s": s["times"]["solve_s"], "iterations": s["iterations"],
            "threads": s.get("threads")}


def loadavg():
    with open("/proc/loadavg") as f:
        return f.read().split()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ghpf", default=os.path.join(ROOT, "build/release/apps/ghpf"))
    ap.add_argument("--baseline", help="a second ghpf binary, run as BASE:auto")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--sizes", default="512,1000,2000")
    ap.add_argument("--loads", default="idle,yes")
    ap.add_argument("--out", default=os.path.join(ROOT, "out/threads"))
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    configs = [("1", args.ghpf, "1"), ("2", args.ghpf, "2"), ("auto", args.ghpf, "auto")]
    if args.baseline:
        configs.append(("BASE:auto", args.baseline, "auto"))
    results = []
    for n in [int(s) for s in args.sizes.split(",")]:
        npy = make_map(args.out, n)
        for load in args.loads.split(","):
            busy = None
            if load == "yes":
                busy = subprocess.Popen(["yes"], stdout=subprocess.DEVNULL)
                time.sleep(0.5)
            try:
                samples = {c[0]: [] for c in configs}
                loads = []
                for _ in range(args.runs):
                    for name, exe, threads in configs:
                        loads.append(loadavg())
                        samples[name].append(run(exe, npy, n, threads))
            finally:
                if busy is not None:
                    busy.kill()
                    busy.wait()
            for name, rs in samples.items():
                results.append({"n": n, "load": load, "config": name,
                                "wall_s": statistics.median(r["wall_s"] for r in rs),
                                "solve_s": statistics.median(r["solve_s"] for r in rs),
                                "iterations": rs[0]["iterations"],
                                "threads": sorted({str(r["threads"]) for r in rs}),
                                "runs": rs})
            la = [float(x[0]) for x in loads]
            running = [x[3] for x in loads]
            print(f"{n}^2 {load}: 1-min load {min(la):.2f}-{max(la):.2f}, running at the starts "
                  f"{sorted(set(running))}", file=sys.stderr, flush=True)
            results.append({"n": n, "load": load, "loadavg": loads})
    with open(os.path.join(args.out, "threads.json"), "w") as f:
        json.dump(results, f, indent=1)
    print("| map | load | " + " | ".join(f"{c[0]} wall / solve s" for c in configs)
          + " | 2 / 1 (wall) | auto / 1 (wall) | threads used by auto |")
    print("|" + "---|" * (len(configs) + 5))
    for n in sorted({r["n"] for r in results}):
        for load in args.loads.split(","):
            row = {r["config"]: r for r in results
                   if r["n"] == n and r["load"] == load and "config" in r}
            cells = [f"{row[c[0]]['wall_s']:.2f} / {row[c[0]]['solve_s']:.2f}" for c in configs]
            one = row["1"]["wall_s"]
            print(f"| {n}^2 | {load} | " + " | ".join(cells)
                  + f" | {row['2']['wall_s'] / one:.2f} | {row['auto']['wall_s'] / one:.2f} | "
                  + ",".join(row["auto"]["threads"]) + " |")


if __name__ == "__main__":
    main()
