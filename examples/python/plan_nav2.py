#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Plan on a nav2 map with the ghpf module and draw the plan with matplotlib (Agg, PNG out).

    PYTHONPATH=build/release/python/ghpf_module /usr/bin/python3 examples/python/plan_nav2.py \
        [--map maps/depot/depot.yaml] [--start 2.0,2.0] [--goal 27.5,12.5] [--out out/depot_py.png]

Shows P as grey (black = forbidden), V as iso-lines (0.05 apart), the policy u = -grad V as arrows and the
path in red, all in world metres (x east, y north).
"""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # no display needed: write a file
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import ghpf  # noqa: E402

REPO = pathlib.Path(__file__).resolve().parents[2]


def point(text):
    x, y = (float(v) for v in text.split(","))
    return x, y


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--map", default=REPO / "maps" / "depot" / "depot.yaml", type=pathlib.Path)
    parser.add_argument("--start", default=(2.0, 2.0), type=point, help="X,Y metres")
    parser.add_argument("--goal", default=(27.5, 12.5), type=point, help="X,Y metres")
    parser.add_argument("--out", default=pathlib.Path("out/depot_py.png"), type=pathlib.Path)
    args = parser.parse_args()

    world = ghpf.load_map(args.map)
    result = ghpf.plan(world, args.start, args.goal)
    m, r = result.metrics, result.report
    print(f"path {m.length:.1f} m, risk {m.risk:.1f} m, min P {m.min_fitness:.2f}, "
          f"{r.iterations} iterations ({r.solver}), {result.times['total']:.2f} s")

    v = np.ma.masked_where(result.potential.state < 2, result.potential.v)
    u = ghpf.policy(result.potential)
    fig, ax = plt.subplots(figsize=(10, 10 * world.shape[0] / world.shape[1] + 1), dpi=110)
    ax.imshow(world.p, cmap="gray", vmin=0, vmax=1, origin="lower", extent=world.extent)
    ax.contour(v, levels=np.linspace(0.05, 0.95, 19), cmap="viridis", linewidths=0.8,
               origin="lower", extent=world.extent)
    step = max(1, max(world.shape) // 40)
    js, is_ = np.mgrid[0 : world.shape[0] : step, 0 : world.shape[1] : step]
    x0, _, y0, _ = world.extent
    h = world.resolution
    ux, uy = u[js, is_, 0], u[js, is_, 1]
    norm = np.hypot(ux, uy)
    keep = norm > 0
    ax.quiver(x0 + (is_[keep] + 0.5) * h, y0 + (js[keep] + 0.5) * h, ux[keep] / norm[keep],
              uy[keep] / norm[keep], color="tab:blue", alpha=0.6, scale=60, width=0.002)
    ax.plot(result.path[:, 0], result.path[:, 1], color="red", linewidth=2, label="path")
    ax.plot(*args.start, "o", color="lime", markersize=9, label="start")
    ax.plot(*args.goal, "o", markerfacecolor="none", color="red", markersize=11, label="goal")
    ax.set_xlabel("x (m, east)")
    ax.set_ylabel("y (m, north)")
    ax.set_title(f"{args.map.name}: {m.length:.1f} m, risk {m.risk:.1f} m")
    ax.legend(loc="lower right")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out, bbox_inches="tight")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
