// SPDX-License-Identifier: Apache-2.0
// Reporting a failure the way docs/cli.md promises: one stderr line, and JSON when asked.
#pragma once

#include <string_view>

#include "ghpf/error.hpp"

namespace ghpf::cli {

/// Prints `ghpf: error: <message>` as exactly one line on stderr (newlines in the message are
/// folded into spaces) and, if `json`, {"error": name, "message": ...} on stdout. Returns the
/// exit code of `code`.
int report_error(ErrorCode code, std::string_view message, bool json);

}  // namespace ghpf::cli
