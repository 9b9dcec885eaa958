#!/usr/bin/env bash
# The test suite from a fresh clone: install missing Debian packages, build,
# and run every test through ctest.
#
# In CI (CI=true, as CI runners set it and .ci/run does) two more checks follow:
# the whole suite again under AddressSanitizer + UndefinedBehaviorSanitizer
# (the asan preset, halting on the first error), and the fuzzers of the readers
# of scenes and ODE files for FUZZ_RUNS inputs per job each (default 200000, fixed
# seeds; scripts/run-fuzz.sh).  Set CI=true to run them
# by hand.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
bash scripts/install-deps.sh
bash scripts/build.sh release
ctest --preset release -j "$jobs"

if [[ "${CI:-}" == true ]]; then
  echo "run-tests: CI: the suite under ASan + UBSan"
  bash scripts/build.sh asan
  ctest --preset asan -j "$jobs"
  echo "run-tests: CI: fuzzing the readers of user files"
  bash scripts/run-fuzz.sh "${FUZZ_RUNS:-200000}"
fi
