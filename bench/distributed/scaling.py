#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Strong and weak scaling of the distributed plan (docs/distributed.md, "Measured").

Usage: bench/distributed/scaling.py GHPF [--work DIR] [--repeats R] [--n2 N] [--n3 N]
                                        [--solvers mg,hypre-boomeramg,hypre-pfmg]

Writes the maps (NumPy), then for each case runs `ghpf plan` single-process with --solver mg
(the default solver) and under `mpirun -np 1|2` with hypre-boomeramg and hypre-pfmg, --json,
--potential V.npy (no --path: the path gathers V on rank 0). Prints one table row per run:
median total and solve seconds over R repeats, iterations, the largest per-rank peak RSS.
Cases: strong 2D N2^2 (default 4096), strong 3D N3^3 (default 256), weak N2/2 x N2 on 1 rank ->
N2^2 on 2 (its 2-rank run is the strong case's). The map is a smooth random terrain P in [0.05, 1] with square obstacles
(P = 0), start and goal in opposite corners.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

import numpy as np


def terrain(shape, seed):
    rng = np.random.default_rng(seed)
    p = rng.random(shape)
    # A few passes of a box blur: smooth hills, not white noise.
    for _ in range(4):
        for axis in range(len(shape)):
            p = (np.roll(p, 1, axis) + p + np.roll(p, -1, axis)) / 3.0
    p = (p - p.min()) / (p.max() - p.min())
    p = 0.05 + 0.95 * p
    # Square obstacles on a coarse lattice, clear of the corners.
    step = max(8, shape[-1] // 16)
    idx = [slice(step, s - step) for s in shape]
    sub = p[tuple(idx)]
    mask = np.zeros(sub.shape, dtype=bool)
    block = [slice(0, None, step)] * len(shape)
    mask[tuple(block)] = True
    for axis in range(len(shape)):
        for k in range(1, step // 3):
            mask |= np.roll(mask, 1, axis)
    sub[mask] = 0.0
    return p


def ends(shape):
    # Cell centres one cell in from opposite corners, in metres (resolution 1): x, y[, z].
    lo = ",".join(["1.5"] * len(shape))
    hi = ",".join(str(s - 1.5) for s in reversed(shape))
    return lo, hi


def run(cmd, env):
    out = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=1800)
    if out.returncode != 0:
        sys.exit("failed: %s\n%s" % (" ".join(cmd), out.stderr))
    return json.loads(out.stdout.strip().splitlines()[-1])


def peak_rss_of(summary, time_log):
    if "per_rank" in summary:
        return max(r["peak_rss_bytes"] for r in summary["per_rank"])
    return time_log


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("ghpf")
    ap.add_argument("--work", default="/tmp/ghpf_distributed_bench")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--n2", type=int, default=4096, help="side of the 2D map")
    ap.add_argument("--n3", type=int, default=256, help="side of the 3D volume")
    ap.add_argument("--solvers", default="mg,hypre-boomeramg,hypre-pfmg",
                    help="mg runs single-process, the hypre solvers under mpirun")
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1", OMP_NUM_THREADS="1")
    n2 = a.n2
    n3 = (a.n3, a.n3, a.n3)
    solvers = a.solvers.split(",")
    cases = [
        ("strong-2d", (n2, n2), [1, 2]),
        ("strong-3d", n3, [1, 2]),
        ("weak-2d-1", (n2 // 2, n2), [1]),
    ]
    print("| case | cells | ranks | solver | total s | solve s | iterations | peak RSS a rank, MiB |")
    print("|---|---|---|---|---|---|---|---|")
    for name, shape, ranks in cases:
        path = os.path.join(a.work, "%s_%s.npy" % (name, "x".join(map(str, shape))))
        if not os.path.exists(path):
            np.save(path, terrain(shape, 7))
        start, goal = ends(shape)
        cells = int(np.prod(shape))
        vout = os.path.join(a.work, "V.npy")
        base = ["plan", "--map", path, "--start", start, "--goal", goal, "--json",
                "--potential", vout]
        runs = [("mg", None)] if "mg" in solvers else []
        for k in ranks:
            runs += [(s, k) for s in solvers if s != "mg"]
        for solver, k in runs:
            totals, solves, its, rss = [], [], 0, 0
            for _ in range(a.repeats):
                if k is None:
                    # /usr/bin/time for the single process's peak RSS (the summary has none).
                    cmd = ["/usr/bin/time", "-f", "%M", "-o", os.path.join(a.work, "rss"),
                           a.ghpf] + base + ["--solver", solver]
                    s = run(cmd, env)
                    with open(os.path.join(a.work, "rss")) as f:
                        rss = max(rss, int(f.read().split()[-1]) * 1024)
                    its = s["iterations"]
                else:
                    cmd = ["mpirun", "-np", str(k), "--bind-to", "none",
                           "-x", "GHPF_DISTRIBUTED=1", a.ghpf] + base + ["--solver", solver]
                    s = run(cmd, env)
                    rss = max(rss, max(r["peak_rss_bytes"] for r in s["per_rank"]))
                    its = s["iterations"]
                totals.append(s["times"]["total_s"])
                solves.append(s["times"]["solve_s"])
            print("| %s | %d | %s | %s | %.2f | %.2f | %d | %.0f |" % (
                name, cells, "1 (no MPI)" if k is None else k, solver,
                statistics.median(totals), statistics.median(solves), its, rss / 2**20))
            sys.stdout.flush()


if __name__ == "__main__":
    main()
