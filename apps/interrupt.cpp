// SPDX-License-Identifier: Apache-2.0
#include "interrupt.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <mutex>

namespace ghpf::cli {
namespace {

std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the SIGINT flag must be signal-safe");

extern "C" void on_sigint(int /*signal*/) {
  g_interrupted.store(true, std::memory_order_relaxed);
  std::signal(SIGINT, SIG_DFL);  // the second Ctrl-C is not cooperative
}

void install_handler() {
  struct sigaction action {};
  action.sa_handler = on_sigint;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
}

}  // namespace

InterruptStop::InterruptStop() {
  g_interrupted.store(false);
  install_handler();
  watcher_ = std::jthread([source = source_](std::stop_token own) mutable {
    std::mutex mutex;
    std::condition_variable_any wake;
    std::unique_lock lock(mutex);
    // 20 ms polling: invisible to a user pressing Ctrl-C, negligible CPU; the stop_token wait
    // returns at once when the InterruptStop is destroyed.
    while (!own.stop_requested()) {
      if (g_interrupted.load(std::memory_order_relaxed)) {
        source.request_stop();
        return;
      }
      wake.wait_for(lock, own, std::chrono::milliseconds(20), [] { return false; });
    }
  });
}

InterruptStop::~InterruptStop() {
  watcher_.request_stop();
  watcher_.join();
  std::signal(SIGINT, SIG_DFL);
}

}  // namespace ghpf::cli
