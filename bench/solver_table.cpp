// SPDX-License-Identifier: Apache-2.0
// ghpf_solver_table: the solver table of issue 3 (docs/solver.md, "Benchmark table"). For every
// map kind, size and solver: setup and solve seconds, iterations, the relative residual
// recomputed from P and V, and peak memory per cell, measured with each case in a fresh child
// process (its peak RSS from wait4, and the solve's own peak from /proc/self, table_case.hpp).
// Medians over --repeats runs. Prints one Markdown table, a row as soon as it is measured.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "ghpf/error.hpp"
#include "ghpf/solver/solver.hpp"
#include "table_case.hpp"
#include "table_maps.hpp"

namespace ghpf::bench {
namespace {

struct Options {
  std::vector<int> sizes{256, 512, 1024, 2048, 4096};
  std::vector<int> sizes_3d{64, 128, 256};  // n^3 volumes of the generated kinds
  std::vector<std::string> kinds;           // empty: all
  std::vector<std::string> solvers;         // empty: all that make_solver knows
  int repeats = 3;
  double tol = 1e-8;
  int max_iterations = 300;
  int cg_max_size = 1024;
  int cg_max_size_3d = 128;
  int timeout_seconds = 900;
  std::string data_dir = GHPF_SHARED_DATA_DIR;
  // Internal: run one case in this process and print its result line.
  std::vector<std::string> child;
};

MapSources sources_in(const std::string& data_dir) {
  return {std::filesystem::path(data_dir) / "movingai/maps/mazes/maze512-1-0.map",
          std::filesystem::path(data_dir) / "terrain/jacksboro_elevation_m.npy"};
}

// --max-iter bounds the multigrid solvers (PFMG stalls on obstacle maps); plain CG needs O(n)
// iterations and keeps its own default limit (20 (nx + ny) + 1000).
SolverParams params_of(const Options& o, const std::string& solver) {
  SolverParams p;
  p.rel_tol = o.tol;
  p.max_iterations = solver == "cg" ? 0 : o.max_iterations;
  return p;
}

int run_child(const Options& o) {
  try {
    const auto kind = parse_table_kind(o.child.at(0));
    if (!kind) throw Error(ErrorCode::kUsage, "unknown kind " + o.child.at(0));
    const int n = std::stoi(o.child.at(1));
    const CaseResult r = o.child.at(3) == "3"
                             ? run_volume_case(*kind, n, o.child.at(2), params_of(o, o.child.at(2)))
                             : run_case(*kind, n, o.child.at(2), params_of(o, o.child.at(2)),
                                        sources_in(o.data_dir));
    std::printf("ok %d %d %.9g %.9g %.6g %.6g %zu %.9g\n", r.iterations, r.converged ? 1 : 0,
                r.setup_seconds, r.solve_seconds, r.solver_residual, r.independent_residual,
                r.cells, r.solver_bytes);
    return 0;
  } catch (const std::exception& e) {
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    std::printf("error %s\n", what.c_str());
    return 1;
  }
}

struct Measured {
  CaseResult result;
  double peak_rss_bytes = 0.0;  // the child's whole-process peak (ru_maxrss)
  std::string failure;          // empty when it ran
};

// A double as text that reads back to the same value (std::to_string prints 1e-8 as 0.000000).
std::string exact_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

Measured spawn_case(const Options& o, const std::string& kind, int n, int dim,
                    const std::string& solver) {
  Measured m;
  int fds[2];
  if (pipe(fds) != 0) throw Error(ErrorCode::kIo, "pipe failed");
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  const std::vector<std::string> args{self,         "--child",
                                      kind,         std::to_string(n),
                                      solver,       std::to_string(dim),
                                      "--tol",      exact_text(o.tol),
                                      "--max-iter", std::to_string(o.max_iterations),
                                      "--data",     o.data_dir};
  const pid_t pid = fork();
  if (pid < 0) throw Error(ErrorCode::kIo, "fork failed");
  if (pid == 0) {
    dup2(fds[1], STDOUT_FILENO);
    close(fds[0]);
    close(fds[1]);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    alarm(static_cast<unsigned>(o.timeout_seconds));  // survives exec: a stuck case is killed
    execv(self.c_str(), argv.data());
    _exit(127);
  }
  close(fds[1]);
  std::string text;
  char buffer[4096];
  for (ssize_t got; (got = read(fds[0], buffer, sizeof buffer)) > 0;) text.append(buffer, got);
  close(fds[0]);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  m.peak_rss_bytes = static_cast<double>(usage.ru_maxrss) * 1024.0;  // Linux: KiB
  std::istringstream line(text);
  std::string tag;
  line >> tag;
  if (tag == "ok") {
    int converged = 0;
    line >> m.result.iterations >> converged >> m.result.setup_seconds >> m.result.solve_seconds >>
        m.result.solver_residual >> m.result.independent_residual >> m.result.cells >>
        m.result.solver_bytes;
    m.result.converged = converged != 0;
  } else if (tag == "error") {
    std::getline(line, m.failure);
    m.failure = "error:" + m.failure;
  } else if (WIFSIGNALED(status)) {
    m.failure = WTERMSIG(status) == SIGALRM
                    ? "timeout (" + std::to_string(o.timeout_seconds) + " s)"
                    : std::string("killed by signal ") + strsignal(WTERMSIG(status));
  } else {
    m.failure = "no result (exit " + std::to_string(WEXITSTATUS(status)) + ")";
  }
  return m;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t k = v.size() / 2;
  return v.size() % 2 ? v[k] : 0.5 * (v[k - 1] + v[k]);
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown CPU";
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

void print_header(const Options& o) {
  const std::time_t now = std::time(nullptr);
  char when[64];
  std::strftime(when, sizeof when, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  const char* threads = std::getenv("OMP_NUM_THREADS");
  std::printf(
      "ghpf_solver_table, %s: %s, %u hardware threads, OMP_NUM_THREADS=%s, load average "
      "%s at start\n",
      when, cpu_model().c_str(), std::thread::hardware_concurrency(), threads ? threads : "(unset)",
      load_average().c_str());
  std::printf(
      "relative residual %.0e from x0 = 0, at most %d iterations (cg: its own limit), median of %d "
      "run(s) per "
      "row, each in a fresh process; CG only up to %d^2 and %d^3\n\n",
      o.tol, o.max_iterations, o.repeats, o.cg_max_size, o.cg_max_size_3d);
  std::printf(
      "| map | n | solver | its | setup s | solve s | total s | ns/cell | rel. residual | "
      "peak B/cell | solve B/cell |\n");
  std::printf("|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
}

void print_row(const std::string& kind, int n, int dim, const std::string& solver,
               const std::vector<Measured>& runs) {
  std::printf("| %s | %d^%d | %s | ", kind.c_str(), n, dim, solver.c_str());
  for (const Measured& m : runs) {
    if (!m.failure.empty()) {
      std::printf("%s | | | | | | | |\n", m.failure.c_str());
      return;
    }
  }
  std::vector<double> setup, solve, total, peak, solver_bytes;
  for (const Measured& m : runs) {
    setup.push_back(m.result.setup_seconds);
    solve.push_back(m.result.solve_seconds);
    total.push_back(m.result.setup_seconds + m.result.solve_seconds);
    peak.push_back(m.peak_rss_bytes);
    solver_bytes.push_back(m.result.solver_bytes);
  }
  const CaseResult& r = runs.front().result;
  const double cells = static_cast<double>(r.cells);
  std::printf("%d%s | %.3f | %.3f | %.3f | %.0f | %.1e | %.0f | %.0f |\n", r.iterations,
              r.converged ? "" : " (not converged)", median(setup), median(solve), median(total),
              1e9 * median(total) / cells, r.independent_residual, median(peak) / cells,
              median(solver_bytes) / cells);
}

int run_table(const Options& o) {
  std::vector<std::string> kinds = o.kinds;
  if (kinds.empty()) {
    for (TableKind k : all_table_kinds()) kinds.emplace_back(table_kind_name(k));
  }
  for (const std::string& k : kinds) {
    if (!parse_table_kind(k)) throw Error(ErrorCode::kUsage, "unknown map kind '" + k + "'");
  }
  std::vector<std::string> solvers = o.solvers.empty() ? solver_names() : o.solvers;
  for (const std::string& s : solvers) make_solver(s);  // an unknown name fails here, once
  print_header(o);
  for (int dim : {2, 3}) {
    for (const std::string& kind : kinds) {
      if (dim == 3 && !has_volume(*parse_table_kind(kind))) continue;
      for (int n : dim == 2 ? o.sizes : o.sizes_3d) {
        if (n <= 0) continue;
        for (const std::string& solver : solvers) {
          const int cg_limit = dim == 2 ? o.cg_max_size : o.cg_max_size_3d;
          if (solver == "cg" && n > cg_limit) {
            std::printf("| %s | %d^%d | cg | skipped: above --cg-max-size%s %d | | | | | | | |\n",
                        kind.c_str(), n, dim, dim == 2 ? "" : "-3d", cg_limit);
            continue;
          }
          std::vector<Measured> runs;
          for (int r = 0; r < o.repeats; ++r) {
            runs.push_back(spawn_case(o, kind, n, dim, solver));
            if (!runs.back().failure.empty()) break;
          }
          print_row(kind, n, dim, solver, runs);
          std::fflush(stdout);
        }
      }
    }
  }
  std::printf("\nload average %s at the end\n", load_average().c_str());
  return 0;
}

}  // namespace
}  // namespace ghpf::bench

int main(int argc, char** argv) {
  ghpf::bench::Options o;
  CLI::App app{"The solver table of docs/solver.md: every solver on every map kind and size"};
  app.add_option("--sizes", o.sizes, "Map sides n (n x n cells); 0 for none")->delimiter(',');
  app.add_option("--sizes-3d", o.sizes_3d, "Volume sides n (n^3 voxels); 0 for none")
      ->delimiter(',');
  app.add_option("--kinds", o.kinds,
                 "Map kinds: uniform, noise, obstacles_1e-6, obstacles_0, maze, terrain (all)")
      ->delimiter(',');
  app.add_option("--solvers", o.solvers, "Solvers (default: every one built)")->delimiter(',');
  app.add_option("--repeats", o.repeats, "Runs per row; the table shows medians")
      ->check(CLI::PositiveNumber);
  app.add_option("--tol", o.tol, "Relative residual to reach from x0 = 0");
  app.add_option("--max-iter", o.max_iterations, "Iteration limit per solve");
  app.add_option("--cg-max-size", o.cg_max_size, "Largest n for the plain CG solver (2D)");
  app.add_option("--cg-max-size-3d", o.cg_max_size_3d, "Largest n for the plain CG solver (3D)");
  app.add_option("--timeout", o.timeout_seconds, "Seconds before one run is killed")
      ->check(CLI::PositiveNumber);
  app.add_option("--data", o.data_dir, "The public data folder (maze and terrain maps)");
  app.add_option("--child", o.child, "internal: run one case")->expected(4)->group("");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    return o.child.empty() ? ghpf::bench::run_table(o) : ghpf::bench::run_child(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ghpf_solver_table: error: %s\n", e.what());
    return 2;
  }
}
