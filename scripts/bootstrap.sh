#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# From a fresh Debian 12 machine to a built ghpf in one command (README.md):
#   bash scripts/bootstrap.sh demo   install missing packages, build Release, plan on the demo map
#   bash scripts/bootstrap.sh test   install missing packages, build and ctest a Release tree, an
#                                    ASan+UBSan tree (GHPF_SANITIZE=ON, -O1 -g1) and a
#                                    serial tree (GHPF_OPENMP=OFF, no hypre, no Python), then run
#                                    each libFuzzer harness 20 s (clang tree build/fuzz)
#   bash scripts/bootstrap.sh deps   only install the missing packages
# Exits non-zero if any step fails. GHPF_JOBS (default 2) sets build and ctest parallelism.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."

readonly PACKAGES=(
  cmake ninja-build g++ pkg-config
  libcli11-dev nlohmann-json3-dev libyaml-cpp-dev libpng-dev zlib1g-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  libhypre-dev openmpi-bin
  libnetcdf-dev
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib
  clang libclang-rt-14-dev
)
readonly JOBS=${GHPF_JOBS:-2}
readonly RELEASE_DIR=build/release
readonly SANITIZE_DIR=build/sanitize
readonly SERIAL_DIR=build/serial
readonly FUZZ_DIR=build/fuzz
readonly SANITIZE_OPT="-O1 -g1 -DNDEBUG"
# Seconds each libFuzzer harness runs in `test` (15 harnesses: 5 minutes in all).
readonly FUZZ_SECONDS=${GHPF_FUZZ_SECONDS:-20}

# The default demo (maps/README.md): across the Jacksboro fault DEM, slope-graded P, 90 m cells.
readonly DEMO_MAP=maps/jacksboro/jacksboro.yaml
readonly DEMO_START=4500,23500
readonly DEMO_GOAL=27700,2600

say() { printf 'bootstrap: %s\n' "$*" >&2; }
die() { say "error: $*"; exit 1; }

install_packages() {
  if ! command -v dpkg-query >/dev/null 2>&1; then
    say "no dpkg-query (not Debian?): not installing; needs ${PACKAGES[*]}"
    return 0
  fi
  local missing=() p
  for p in "${PACKAGES[@]}"; do
    if [[ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)" != "install ok installed" ]]; then
      missing+=("$p")
    fi
  done
  if [[ ${#missing[@]} -eq 0 ]]; then
    say "all ${#PACKAGES[@]} Debian packages present"
    return 0
  fi
  local as_root=()
  if [[ $(id -u) -ne 0 ]]; then
    command -v sudo >/dev/null 2>&1 || die "missing packages (${missing[*]}) and not root, no sudo"
    as_root=(sudo)
  fi
  say "installing ${missing[*]}"
  "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
  "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive \
    apt-get install -y --no-install-recommends "${missing[@]}"
}

# configure DIR CMAKE_ARGS...: a Ninja tree; one left by another generator is ours to replace.
configure() {
  local dir=$1
  shift
  if [[ -f "$dir/CMakeCache.txt" ]] && ! grep -qx 'CMAKE_GENERATOR:INTERNAL=Ninja' "$dir/CMakeCache.txt"; then
    say "$dir was configured with another generator: removing it"
    rm -rf -- "$dir"
  fi
  cmake -S . -B "$dir" -G Ninja "$@"
}

# run_ctest DIR: ctest with failures shown; its summary line is kept for the final report.
run_ctest() {
  local dir=$1
  ctest --test-dir "$dir" --output-on-failure --no-tests=error -j "$JOBS" 2>&1 | tee "$dir/ctest.log"
}

summary_of() { [[ -f "$1/ctest.log" ]] && grep -E 'tests passed|No tests were found' "$1/ctest.log" | tail -n 1 || true; }

cmd_demo() {
  install_packages
  configure "$RELEASE_DIR" -DCMAKE_BUILD_TYPE=Release
  # Only the CLI if the tree has that target (faster); otherwise everything.
  if ninja -C "$RELEASE_DIR" -t query ghpf >/dev/null 2>&1; then
    cmake --build "$RELEASE_DIR" -j "$JOBS" --target ghpf
  else
    cmake --build "$RELEASE_DIR" -j "$JOBS"
  fi
  local exe=$RELEASE_DIR/apps/ghpf
  [[ -x "$exe" ]] || die "$exe was not built"
  mkdir -p out
  say "planning on $DEMO_MAP from $DEMO_START to $DEMO_GOAL"
  "$exe" plan --map "$DEMO_MAP" --start "$DEMO_START" --goal "$DEMO_GOAL" \
    --png out/demo.png --path out/demo_path.json
  say "wrote out/demo.png and out/demo_path.json"
}

cmd_test() {
  install_packages
  if [[ ! -d ../shared/data ]]; then
    say "note: ../shared/data is missing; tests that read the public data may skip or fail"
  fi
  local release_rc=0 sanitize_rc=0 sanitize_note=

  configure "$RELEASE_DIR" -DCMAKE_BUILD_TYPE=Release
  cmake --build "$RELEASE_DIR" -j "$JOBS"
  run_ctest "$RELEASE_DIR" || release_rc=$?

  # Benchmarks are built (and smoke-tested, if they register tests) in the Release tree only.
  # The three check trees below are unity builds (one compile per 8 sources: 41 % less compile
  # CPU on the tests) and the sanitizer tree is -O1 with line tables only (-g1: ASan and UBSan
  # still report file:line), half the compile CPU of -O2 -g for a slower test run. The Release
  # tree, the one users build, stays one compile per source, so it alone still catches a
  # source that compiles only after another's includes.
  configure "$SANITIZE_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGHPF_SANITIZE=ON \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$SANITIZE_OPT" -DCMAKE_UNITY_BUILD=ON \
    -DGHPF_BUILD_BENCH=OFF
  rm -f "$SANITIZE_DIR/ctest.log"
  if cmake --build "$SANITIZE_DIR" -j "$JOBS"; then
    ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0} \
      UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
      run_ctest "$SANITIZE_DIR" || sanitize_rc=$?
  else
    sanitize_rc=$?
    sanitize_note="build failed"
  fi

  # The second configuration a user may build: no OpenMP (the solver's serial paths) and no
  # hypre, so that neither can stop compiling unseen. Benchmarks and Python stay in Release.
  local serial_rc=0 serial_note=
  configure "$SERIAL_DIR" -DCMAKE_BUILD_TYPE=Release -DGHPF_OPENMP=OFF -DGHPF_HYPRE=OFF \
    -DGHPF_PYTHON=OFF -DGHPF_BUILD_BENCH=OFF -DCMAKE_UNITY_BUILD=ON
  rm -f "$SERIAL_DIR/ctest.log"
  if cmake --build "$SERIAL_DIR" -j "$JOBS"; then
    run_ctest "$SERIAL_DIR" || serial_rc=$?
  else
    serial_rc=$?
    serial_note="build failed"
  fi

  # The fuzzers last, after every other test: only the library and the harnesses, built by clang
  # with libFuzzer, ASan and UBSan; any finding fails the run (docs/reliability.md).
  local fuzz_rc=0 fuzz_note=
  configure "$FUZZ_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
    -DCMAKE_CXX_COMPILER=clang++ -DGHPF_FUZZ=ON -DGHPF_BUILD_TESTS=OFF -DGHPF_BUILD_APPS=OFF \
    -DGHPF_BUILD_BENCH=OFF -DGHPF_BUILD_EXAMPLES=OFF -DGHPF_PYTHON=OFF -DGHPF_INSTALL=OFF \
    -DGHPF_OPENMP=OFF -DCMAKE_UNITY_BUILD=ON
  if cmake --build "$FUZZ_DIR" -j "$JOBS" --target fuzz_all; then
    bash scripts/fuzz.sh "$FUZZ_DIR" "$FUZZ_SECONDS" || fuzz_rc=$?
  else
    fuzz_rc=$?
    fuzz_note="build failed"
  fi

  say "release  (ctest rc $release_rc): $(summary_of "$RELEASE_DIR")"
  say "sanitize (rc $sanitize_rc): ${sanitize_note:-$(summary_of "$SANITIZE_DIR")}"
  say "serial   (rc $serial_rc): ${serial_note:-$(summary_of "$SERIAL_DIR")}"
  say "fuzz     (rc $fuzz_rc): ${fuzz_note:-$(tail -n 1 "$FUZZ_DIR/fuzz_runs.log" 2>/dev/null || true)}"
  if [[ $release_rc -ne 0 || $sanitize_rc -ne 0 || $serial_rc -ne 0 || $fuzz_rc -ne 0 ]]; then
    die "a build or a test failed"
  fi
}

usage() { sed -n '3,10p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }

case "${1:-}" in
  demo) cmd_demo ;;
  test) cmd_test ;;
  deps) install_packages ;;
  -h | --help) usage ;;
  *) usage >&2; exit 2 ;;
esac
