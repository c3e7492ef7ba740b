// SPDX-License-Identifier: Apache-2.0
// Ctrl-C as a cooperative stop: SIGINT -> std::stop_source -> the solver's stop token.
#pragma once

#include <stop_token>
#include <thread>

namespace ghpf::cli {

/// While alive, the first SIGINT requests stop on token(); the solver then throws
/// Error(kCancelled) and the CLI exits 10. A second SIGINT ends the process at once (default
/// action), so a stuck run can still be killed.
class InterruptStop {
 public:
  InterruptStop();
  ~InterruptStop();
  InterruptStop(const InterruptStop&) = delete;
  InterruptStop& operator=(const InterruptStop&) = delete;

  std::stop_token token() const { return source_.get_token(); }

 private:
  std::stop_source source_;
  // request_stop() is not async-signal-safe (it may lock and run callbacks), so the handler
  // only sets a lock-free flag and this thread turns the flag into a stop request.
  std::jthread watcher_;
};

}  // namespace ghpf::cli
