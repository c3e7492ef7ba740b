// SPDX-License-Identifier: Apache-2.0
// ghpf_mg_compare: a quick harness that times linear solvers side by side on the same systems,
// in one process (old vs new ratios are measured in the same run), and measures peak memory.
//
//   ghpf_mg_compare [--reps R] [--3d] [--mem] KIND SIZE SOLVER...
// KIND: uniform noise obstacles obstacles_floor maze smooth. SIZE: the side (cells).
// Prints one line per solver: median setup, solve and total seconds over R runs, iterations,
// and the relative residual recomputed here. --mem runs the first solver once and prints the
// growth of the peak resident size over the assembled system, per cell (getrusage).
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "ghpf/io/movingai.hpp"
#include "ghpf/potential/potential.hpp"
#include "ghpf/solver/solver.hpp"

namespace {

using ghpf::StencilSystem;

struct Problem {
  StencilSystem a;
  std::vector<double> b;
};

double hm(double x, double y) {
  return x > 0 && y > 0 ? 2 * x * y / (x + y) : 0.0;
}

// P on an n x n (x n) grid of the kind; the smooth terrain is a sum of a few sines.
std::vector<double> fitness(const std::string& kind, int n, int nz) {
  const std::size_t cells = static_cast<std::size_t>(n) * n * nz;
  std::vector<double> p(cells, 1.0);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  if (kind == "noise") {
    for (double& v : p) v = 0.01 + 0.99 * u(rng);
  } else if (kind == "obstacles" || kind == "obstacles_floor") {
    const double blocked = kind == "obstacles" ? 0.0 : 1e-6;
    for (double& v : p) v = u(rng) < 0.3 ? blocked : 1.0;
  } else if (kind == "smooth") {
    for (std::size_t c = 0; c < cells; ++c) {
      const double x = static_cast<double>(c % n) / n, y = static_cast<double>(c / n % n) / n;
      const double z = static_cast<double>(c / (static_cast<std::size_t>(n) * n)) / n;
      p[c] = 0.02 + 0.49 * (2 + std::sin(6.1 * x + 1) * std::cos(4.3 * y) + std::sin(5.0 * z)) /
                        2.0 * 0.98;
    }
  } else if (kind == "maze") {
    const ghpf::FitnessMap m = ghpf::io::read_movingai_map(
        std::filesystem::path(GHPF_SHARED_DATA_DIR) / "movingai/maps/mazes/maze512-1-0.map");
    const int mx = m.geometry().nx, my = m.geometry().ny;
    for (std::size_t c = 0; c < cells; ++c) {
      const int i = static_cast<int>(c % n), j = static_cast<int>(c / n % n);
      p[c] = m(static_cast<int>(static_cast<long>(i) * mx / n),
               static_cast<int>(static_cast<long>(j) * my / n)) > 0
                 ? 1.0
                 : 0.0;
    }
  } else if (kind != "uniform") {
    std::fprintf(stderr, "unknown kind %s\n", kind.c_str());
    std::exit(2);
  }
  return p;
}

// The GHPF system: harmonic-mean faces; the largest connected region of P > 0 takes part, with
// V = 1 at its first cell (lower-left) and V = 0 at its last (upper-right).
Problem assemble(const std::vector<double>& p, int n, int nz) {
  Problem q;
  StencilSystem& a = q.a;
  a.nx = a.ny = n;
  a.nz = nz;
  const std::size_t cells = p.size(), sy = n, sz = static_cast<std::size_t>(n) * n;
  auto each = [&](std::size_t c, auto&& f) {
    const std::size_t i = c % n, j = c / sy % n, k = c / sz;
    if (i + 1 < static_cast<std::size_t>(n)) f(c + 1);
    if (i > 0) f(c - 1);
    if (j + 1 < static_cast<std::size_t>(n)) f(c + sy);
    if (j > 0) f(c - sy);
    if (nz > 1 && k + 1 < static_cast<std::size_t>(nz)) f(c + sz);
    if (nz > 1 && k > 0) f(c - sz);
  };
  // Components of P > 0; the largest takes part, from its first cell (source) to its last.
  std::vector<std::uint32_t> label(cells, 0);
  std::uint32_t best = 0, count = 0;
  std::size_t best_size = 0;
  for (std::size_t s0 = 0; s0 < cells; ++s0) {
    if (label[s0] || !(p[s0] > 0)) continue;
    label[s0] = ++count;
    std::size_t size = 0;
    std::deque<std::size_t> todo{s0};
    while (!todo.empty()) {
      const std::size_t c = todo.front();
      todo.pop_front();
      ++size;
      each(c, [&](std::size_t d) {
        if (!label[d] && p[d] > 0) {
          label[d] = count;
          todo.push_back(d);
        }
      });
    }
    if (size > best_size) {
      best_size = size;
      best = count;
    }
  }
  std::vector<std::uint8_t> seen(cells, 0);
  for (std::size_t c = 0; c < cells; ++c) seen[c] = label[c] == best;
  std::size_t source = 0, sink = cells - 1;
  while (!seen[source]) ++source;
  while (!seen[sink]) --sink;
  a.east.assign(cells, 0.0);
  a.north.assign(cells, 0.0);
  if (nz > 1) a.up.assign(cells, 0.0);
  a.diag_extra.assign(cells, 0.0);
  a.unknown.assign(cells, 0);
  q.b.assign(cells, 0.0);
  for (std::size_t c = 0; c < cells; ++c) a.unknown[c] = seen[c] && c != source && c != sink;
  auto couple = [&](std::size_t c, std::size_t d, std::vector<double>& slot) {
    const double g = hm(p[c], p[d]);
    if (g == 0.0 || !(seen[c] && seen[d])) return;
    if (a.unknown[c] && a.unknown[d]) {
      slot[c] = g;
    } else if (a.unknown[c] || a.unknown[d]) {
      const std::size_t u = a.unknown[c] ? c : d, f = a.unknown[c] ? d : c;
      a.diag_extra[u] += g;
      q.b[u] += f == source ? g : 0.0;
    }
  };
  for (std::size_t c = 0; c < cells; ++c) {
    const std::size_t i = c % n, j = c / sy % n, k = c / sz;
    if (i + 1 < static_cast<std::size_t>(n)) couple(c, c + 1, a.east);
    if (j + 1 < static_cast<std::size_t>(n)) couple(c, c + sy, a.north);
    if (nz > 1 && k + 1 < static_cast<std::size_t>(nz)) couple(c, c + sz, a.up);
  }
  return q;
}

double peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) * 1024.0;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 3;
  bool three_d = false, mem = false;
  std::vector<std::string> args;
  for (int k = 1; k < argc; ++k) {
    const std::string s = argv[k];
    if (s == "--reps" && k + 1 < argc) {
      reps = std::atoi(argv[++k]);
    } else if (s == "--3d") {
      three_d = true;
    } else if (s == "--mem") {
      mem = true;
    } else {
      args.push_back(s);
    }
  }
  if (args.size() < 3) {
    std::fprintf(stderr, "usage: ghpf_mg_compare [--reps R] [--3d] [--mem] KIND SIZE SOLVER...\n");
    return 2;
  }
  const int n = std::atoi(args[1].c_str());
  const int nz = three_d ? n : 1;
  Problem q = assemble(fitness(args[0], n, nz), n, nz);
  const double cells = static_cast<double>(q.a.size());
  std::vector<double> x(q.a.size()), r(q.a.size());
  if (mem) reps = 1;
  const double rss_before = peak_rss_bytes();
  for (std::size_t s = 2; s < args.size(); ++s) {
    std::vector<double> setup, solve, total;
    ghpf::SolveReport rep;
    for (int k = 0; k < reps; ++k) {
      std::fill(x.begin(), x.end(), 0.0);
      ghpf::SolverParams params;
      params.rel_tol = 1e-8;
      params.max_iterations = 2000;
      rep = ghpf::make_solver(args[s])->solve(q.a, q.b, x, params, {});
      setup.push_back(rep.setup_seconds);
      solve.push_back(rep.solve_seconds);
      total.push_back(rep.setup_seconds + rep.solve_seconds);
    }
    ghpf::residual(q.a, q.b, x, r);
    const double rel = ghpf::norm_unknowns(q.a, r) / ghpf::norm_unknowns(q.a, q.b);
    std::printf(
        "%-16s %-6s %5d%s  setup %8.4f  solve %8.4f  total %8.4f s  its %4d  rel %.1e  "
        "%.1f ns/cell\n",
        args[0].c_str(), args[s].c_str(), n, three_d ? "^3" : "^2", median(setup), median(solve),
        median(total), rep.iterations, rel, 1e9 * median(total) / cells);
    if (mem) {
      std::printf("peak rss %.0f MB: %.1f bytes/cell in all, %.1f bytes/cell for the solve\n",
                  peak_rss_bytes() / 1e6, peak_rss_bytes() / cells,
                  (peak_rss_bytes() - rss_before) / cells);
      break;
    }
  }
  return 0;
}
