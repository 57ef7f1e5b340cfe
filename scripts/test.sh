#!/usr/bin/env bash
# The whole test suite, as CI runs it, in four parts:
#   release  Release build (benchmarks built, not run) and every test
#   address  AddressSanitizer + LeakSanitizer + UndefinedBehaviorSanitizer Debug build (clang)
#            and every test
#   thread   ThreadSanitizer Debug build and the tests of the code that runs threads
#   fuzz     every libFuzzer target a few seconds on its seeds (scripts/fuzz.sh runs them longer)
#
#   scripts/test.sh [PART...]      (default: release and fuzz; address and thread on request)
#
# Build folders: build (SRPS_BUILD_DIR), build-sanitize, build-thread.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/sanitizer-builds.sh

jobs=$(nproc)
parts=("$@")
[ ${#parts[@]} -eq 0 ] && parts=(release fuzz)

# The suites whose code runs threads: the visual hull, camera refinement, recognition, the ray
# caster's concurrent queries and the evaluators' parallel checks.
thread_tests='VisualHull|CarveModel|CameraRefinement|Recognition|RayCaster|Linf|L1ThreeContacts'

for part in "${parts[@]}"; do
  start=$SECONDS
  case "$part" in
    release)
      build=${SRPS_BUILD_DIR:-build}
      cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
      cmake --build "$build" --parallel "$jobs"
      ctest --test-dir "$build" --output-on-failure --parallel "$jobs" ;;
    address)
      configure_address_build build-sanitize
      cmake --build build-sanitize --parallel "$jobs"
      ctest --test-dir build-sanitize --output-on-failure --parallel "$jobs" ;;
    thread)
      configure_thread_build build-thread
      cmake --build build-thread --parallel "$jobs" --target modeling_tests perception_tests carving_tests grasping_tests
      ctest --test-dir build-thread --output-on-failure --parallel "$jobs" -R "$thread_tests" ;;
    fuzz)
      [ -f build-sanitize/CMakeCache.txt ] || configure_address_build build-sanitize
      scripts/fuzz.sh --build build-sanitize --time 5 ;;
    *)
      echo "test.sh: unknown part '$part' (release, address, thread, fuzz)" >&2
      exit 2 ;;
  esac
  echo "test.sh: $part passed in $((SECONDS - start)) s" >&2
done
