# How the sanitizer and fuzzing builds are configured; sourced by scripts/test.sh and scripts/fuzz.sh.
#
# All are Debug builds (assertions on, Eigen's included) by clang, whose libFuzzer the fuzz targets
# need, at -O2: the sanitizers' authors recommend -O1 or more, and the suite's real data sets
# (carving the Middlebury and EPVH sets, the YCB programs) need the speed to stay within CI's time.
# Line tables are the debug information a sanitizer report needs (file and line of each frame);
# full -g made the compiles about 7 % slower (recognition.cpp, address build: 64.6 s against 60.1 s).
# Benchmarks are left out: they are never part of a test run. The libraries are static there:
# position-independent code would only slow the sanitized suite, and neither the installed package
# nor the Python module is built with sanitizers.
sanitizer_common=(-G Ninja -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_C_FLAGS_DEBUG=-gline-tables-only -O2"
                  "-DCMAKE_CXX_FLAGS_DEBUG=-gline-tables-only -O2" -DSRPS_BUILD_BENCHMARKS=OFF
                  -DSRPS_WERROR=ON -DBUILD_SHARED_LIBS=OFF)

# AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer for the whole suite, with
# the fuzz targets built for a smoke run (coverage of their own sources only: instrumenting the
# libraries would slow the whole suite's build and run).
configure_address_build() {
  CC=clang CXX=clang++ cmake -S . -B "$1" "${sanitizer_common[@]}" -DSRPS_SANITIZE=address,undefined \
    -DSRPS_BUILD_FUZZERS=ON -DSRPS_FUZZ_COVERAGE=harness >/dev/null
}

# The fuzz targets alone, every library instrumented for coverage, for scripts/fuzz.sh's long runs.
configure_fuzz_build() {
  CC=clang CXX=clang++ cmake -S . -B "$1" "${sanitizer_common[@]}" -DSRPS_SANITIZE=address,undefined \
    -DSRPS_BUILD_FUZZERS=ON -DSRPS_FUZZ_COVERAGE=full -DSRPS_BUILD_TESTS=OFF >/dev/null
}

# ThreadSanitizer, for the tests of the code that runs threads (tests/CMakeLists.txt names them).
configure_thread_build() {
  CC=clang CXX=clang++ cmake -S . -B "$1" "${sanitizer_common[@]}" -DSRPS_SANITIZE=thread \
    -DSRPS_TEST_SET=concurrency >/dev/null
}

# Findings end the process with a report that names file and line; leaks inside the libraries
# srps uses (not srps's own) are listed in tests/sanitizer/lsan.supp with why.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/sanitizer/lsan.supp:print_suppressions=0}
export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/tests/sanitizer/tsan.supp}
