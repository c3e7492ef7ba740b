#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Low-risk paths: the harmonic field (eq. 10) and the risk objective against the exact optimum.

Runs build/release/apps/ghpf (or $GHPF) over map families and prints the markdown table of
docs/benchmarks.md ("Low-risk paths"): per family and objective the success rate, the median /
p90 / worst risk over the optimum (the least evaluated risk of the references, which the exact
16-connected least_risk gives almost everywhere), the median length over the optimum's, the
median total turning and its median ratio to the optimum path's turning, and the median time of
the planner. Every path is scored by the one evaluator (eq. 5 on the map's own P).

Families: MovingAI maps blurred (sigma 1.5 m, walls stay 0), Jacksboro (the demo problem),
white noise, smooth terrain with forbidden holes, nav2 maps. Usage, from the repository root:

    python3 scripts/quality_table.py [--count 6] [--work out/quality] [--variant LABEL=ARGS ...]

--variant names a planner setting and its ghpf options, e.g.
--variant "risk-fitted-1=--objective risk --risk-faces fitted --epsilon 1"; given at least once,
the variants replace the default pair (harmonic, risk).
"""
import argparse
import json
import math
import os
import statistics
import subprocess

import numpy as np

# label -> the ghpf options of the planner setting; --variant replaces them.
VARIANTS = {"harmonic": ["--objective", "harmonic"], "risk": ["--objective", "risk"]}
OBJECTIVES = list(VARIANTS)
M = "../shared/data/movingai"
N2 = "../shared/data/nav2"


def ghpf():
    return os.environ.get("GHPF", "build/release/apps/ghpf")


def run(args):
    return subprocess.run([ghpf()] + args, check=True, capture_output=True, text=True).stdout


def bench_family(map_file, scen, count, work, objective):
    """Records (ghpf, least_risk) per problem of a blurred MovingAI map."""
    jsonl = os.path.join(work, f"{os.path.basename(map_file)}_{objective}.jsonl")
    if not (os.path.exists(jsonl) and os.path.getsize(jsonl) > 0):  # --work keeps the runs
        run(["bench", "movingai", map_file, scen, "--count", str(count), "--blur", "1.5"] +
            VARIANTS[objective] + ["--jsonl", jsonl])
    by_problem = {}
    with open(jsonl) as f:
        for line in f:
            r = json.loads(line)
            if "problem" in r:
                by_problem.setdefault(r["problem"], {})[r["planner"]] = r
    return [(p["ghpf"], p.get("least_risk")) for p in by_problem.values() if "ghpf" in p]


def compare_problem(args, objective, work, name):
    cached = os.path.join(work, f"{name}_{objective}.json")
    if os.path.exists(cached) and os.path.getsize(cached) > 0:
        with open(cached) as f:
            doc = json.load(f)
    else:
        doc = json.loads(run(["compare"] + args + VARIANTS[objective] + ["--json"]))
        with open(cached, "w") as f:
            json.dump(doc, f)
    rows = {r["planner"]: r for r in doc["planners"]}
    return rows["ghpf"], rows.get("least_risk")


def largest_component(free):
    """The largest 4-connected component of a boolean (ny, nx) array."""
    label = np.zeros(free.shape, dtype=np.int32)
    ny, nx = free.shape
    best, best_size, current = 0, 0, 0
    for y0, x0 in zip(*np.nonzero(free)):
        if label[y0, x0]:
            continue
        current += 1
        label[y0, x0] = current
        stack, size = [(y0, x0)], 0
        while stack:
            y, x = stack.pop()
            size += 1
            for yy, xx in ((y + 1, x), (y - 1, x), (y, x + 1), (y, x - 1)):
                if 0 <= yy < ny and 0 <= xx < nx and free[yy, xx] and not label[yy, xx]:
                    label[yy, xx] = current
                    stack.append((yy, xx))
        if size > best_size:
            best, best_size = current, size
    return label == best


def free_ends(npy):
    """Two free cells far apart in the largest connected free region: those nearest the 10 %
    and 90 % corners."""
    p = np.load(npy)
    ys, xs = np.nonzero(largest_component(p > 0.5))
    ny, nx = p.shape
    ends = []
    for fx, fy in [(0.1, 0.1), (0.9, 0.9)]:
        k = np.argmin((xs - fx * nx) ** 2 + (ys - fy * ny) ** 2)
        ends.append(f"{xs[k]},{ys[k]}")
    return ends


def terrain_with_holes(path, n, seed):
    rng = np.random.default_rng(seed)
    x, y = np.meshgrid((np.arange(n) + 0.5) / n, (np.arange(n) + 0.5) / n)
    fx, fy, ph = 1 + 3 * rng.random(), 1 + 3 * rng.random(), 6.28 * rng.random()
    p = 0.05 + 0.95 * 0.5 * (1 + np.sin(6.28 * fx * x + ph) * np.cos(6.28 * fy * y))
    for _ in range(6):
        cx, cy, r = 0.2 + 0.6 * rng.random(), 0.2 + 0.6 * rng.random(), 0.04 + 0.06 * rng.random()
        p[np.hypot(x - cx, y - cy) < r] = 0.0
    corner = ((x < 0.15) & (y < 0.15)) | ((x > 0.85) & (y > 0.85))
    p[corner] = np.maximum(p[corner], 0.5)
    np.save(path, p)


def quantile(values, q):
    v = sorted(values)
    return v[min(len(v) - 1, max(0, math.ceil(q * len(v)) - 1))]


def summarise(name, pairs, objective):
    n = len(pairs)
    ok = [(g, o) for g, o in pairs if g.get("ok") and g.get("risk_ratio") is not None]
    if not ok:
        return f"| {name} | {n} | {objective} | 0/{n} | | | | | | | |"
    rr = [g["risk_ratio"] for g, _ in ok]
    lr = [g["length_ratio"] for g, _ in ok]
    turn = [g["total_turning"] for g, _ in ok]
    tr = [g["total_turning"] / o["total_turning"] for g, o in ok
          if o and o.get("ok") and o["total_turning"] > 0]
    t = [g["time_s"] for g, _ in ok]
    trs = f"{statistics.median(tr):.2f}" if tr else "-"
    return (f"| {name} | {n} | {objective} | {len(ok)}/{n} | {statistics.median(rr):.3f} | "
            f"{quantile(rr, 0.9):.3f} | {max(rr):.3f} | {statistics.median(lr):.3f} | "
            f"{statistics.median(turn):.1f} | {trs} | {statistics.median(t):.3f} |")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--count", type=int, default=6, help="problems per MovingAI map")
    ap.add_argument("--work", default="out/quality")
    ap.add_argument("--variant", action="append", default=[], metavar="LABEL=ARGS",
                    help="a planner setting: a label and its ghpf options (repeatable)")
    a = ap.parse_args()
    global OBJECTIVES
    if a.variant:
        VARIANTS.clear()
        for v in a.variant:
            label, _, opts = v.partition("=")
            VARIANTS[label] = opts.split()
        OBJECTIVES = list(VARIANTS)
    os.makedirs(a.work, exist_ok=True)
    families = []  # (name, {objective: [(ghpf, least_risk)]})

    movingai = [("dao/arena", "dao/arena"), ("dao/den312d", "dao/den312d"),
                ("cities/Berlin_0_256", "cities/Berlin_0_256"), ("rooms/8room_000", "rooms/8room_000"),
                ("random/random512-10-0", "random/random512-10-0"), ("bg512/AR0011SR", "bg512/AR0011SR"),
                ("mazes/maze512-1-0", "mazes/maze512-1-0")]
    for name, stem in movingai:
        m, s = f"{M}/maps/{stem}.map", f"{M}/scenarios/{stem}.map.scen"
        if not os.path.exists(m):
            continue
        families.append((f"{name}, blur 1.5",
                         {o: bench_family(m, s, a.count, a.work, o) for o in OBJECTIVES}))

    jb = ["--map", "maps/jacksboro/jacksboro.yaml", "--start", "4500,23500", "--goal", "27700,2600"]
    families.append(("jacksboro (demo)",
                     {o: [compare_problem(jb, o, a.work, "jacksboro")] for o in OBJECTIVES}))

    noise = {o: [] for o in OBJECTIVES}
    for seed in range(1, 1 + a.count):
        f = os.path.join(a.work, f"noise{seed}.npy")
        run(["map", "noise", "--size", "128,128", "--seed", str(seed), "--low", "0.05", "--out", f])
        args = ["--map", f, "--start-cell", "6,6", "--goal-cell", "121,121"]
        for o in OBJECTIVES:
            noise[o].append(compare_problem(args, o, a.work, f"noise{seed}"))
    families.append(("white noise 128^2, P in [0.05, 1]", noise))

    terrain = {o: [] for o in OBJECTIVES}
    for seed in range(1, 1 + a.count):
        f = os.path.join(a.work, f"terrain{seed}.npy")
        terrain_with_holes(f, 256, seed)
        args = ["--map", f, "--start-cell", "25,25", "--goal-cell", "230,230"]
        for o in OBJECTIVES:
            terrain[o].append(compare_problem(args, o, a.work, f"terrain{seed}"))
    families.append(("smooth terrain 256^2 with 6 holes", terrain))

    nav2 = {o: [] for o in OBJECTIVES}
    for yaml in [f"{N2}/nav2_bringup_maps/depot.yaml", f"{N2}/nav2_bringup_maps/tb3_sandbox.yaml",
                 f"{N2}/nav2_system_tests_maps/map_circular.yaml",
                 f"{N2}/tools_smoother_benchmarking_maps/smoothers_world.yaml"]:
        npy = os.path.join(a.work, os.path.basename(yaml).replace(".yaml", ".npy"))
        run(["map", "convert", "--map", yaml, "--out", npy])
        blurred = npy.replace(".npy", "_blur.npy")
        with open(yaml) as f:
            res = float(next(l for l in f if l.startswith("resolution")).split(":")[1])
        run(["map", "blur", "--map", npy, "--sigma", str(1.5 * res), "--out", blurred])
        # Walls stay walls, as `ghpf bench movingai --blur` does: connectivity is the map's.
        p0, pb = np.load(npy), np.load(blurred)
        np.save(blurred, np.where(p0 > 0, np.clip(pb, 1e-6, 1.0), 0.0))
        s, g = free_ends(npy)
        args = ["--map", blurred, "--start-cell", s, "--goal-cell", g]
        for o in OBJECTIVES:
            nav2[o].append(compare_problem(args, o, a.work, os.path.basename(npy)[:-4]))
    families.append(("nav2 maps (depot, tb3_sandbox, circular, smoothers), blur 1.5 cells", nav2))

    print("| family | problems | objective | success | risk/opt median | p90 | worst | "
          "len/opt median | turning rad | turning / optimum's | time s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for name, by in families:
        for o in OBJECTIVES:
            print(summarise(name if o == OBJECTIVES[0] else "", by[o], o))


if __name__ == "__main__":
    main()
