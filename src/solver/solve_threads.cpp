// SPDX-License-Identifier: Apache-2.0
#include "solver/solve_threads.hpp"

#include <dirent.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace ghpf::detail {

namespace {

// Threads of this process in state R: the caller, and OpenMP workers that still spin after the
// last parallel region (libgomp spins a while before it sleeps). They are in /proc/loadavg's
// count but are not competition.
int own_running_threads() {
  DIR* dir = opendir("/proc/self/task");
  if (dir == nullptr) return 1;
  int running = 0;
  while (const dirent* e = readdir(dir)) {
    if (e->d_name[0] == '.') continue;
    const std::string stat = std::string("/proc/self/task/") + e->d_name + "/stat";
    std::FILE* f = std::fopen(stat.c_str(), "r");
    if (f == nullptr) continue;
    char buf[512];
    const std::size_t got = std::fread(buf, 1, sizeof buf - 1, f);
    std::fclose(f);
    buf[got] = '\0';
    // "pid (comm) S ...": the state follows the last ')', since comm may hold spaces and ')'.
    const char* close = std::strrchr(buf, ')');
    if (close != nullptr && close[1] == ' ' && close[2] == 'R') ++running;
  }
  closedir(dir);
  return running > 0 ? running : 1;
}

}  // namespace

int runnable_other_threads() {
  std::FILE* f = std::fopen("/proc/loadavg", "r");
  if (f == nullptr) return 0;
  double l1 = 0.0, l5 = 0.0, l15 = 0.0;
  int running = 0, total = 0;
  const int fields = std::fscanf(f, "%lf %lf %lf %d/%d", &l1, &l5, &l15, &running, &total);
  std::fclose(f);
  if (fields != 5) return 0;
  return std::max(0, running - own_running_threads());
}

SolveThreads::SolveThreads(std::size_t cells, int param_threads) {
#if defined(_OPENMP)
  saved_ = omp_get_max_threads();
  ThreadInputs in;
  in.requested = param_threads > 0 ? param_threads : saved_;
  const char* env = std::getenv("OMP_NUM_THREADS");
  in.explicit_count = param_threads > 0 || (env != nullptr && env[0] != '\0');
  in.cores = omp_get_num_procs();
  in.cells = cells;
  // /proc is read only when its answer could matter.
  adaptive_ = !in.explicit_count && in.requested > 1 && cells >= kSolveParallelMin;
  if (adaptive_) in.runnable_others = runnable_other_threads();
  inputs_ = in;
  threads_ = most_ = solve_thread_count(in);
  if (threads_ != saved_) omp_set_num_threads(threads_);
#else
  (void)cells;
  (void)param_threads;
#endif
}

void SolveThreads::refresh() {
#if defined(_OPENMP)
  if (!adaptive_) return;
  inputs_.runnable_others = runnable_other_threads();
  const int now = solve_thread_count(inputs_);
  if (now == threads_) return;
  threads_ = now;
  most_ = std::max(most_, now);
  omp_set_num_threads(now);
#endif
}

SolveThreads::~SolveThreads() {
#if defined(_OPENMP)
  if (threads_ != saved_) omp_set_num_threads(saved_);
#endif
}

}  // namespace ghpf::detail
