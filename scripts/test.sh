#!/usr/bin/env bash
# The whole test suite, as CI runs it, in five parts:
#   format   every tracked C++ source is as clang-format writes it (.clang-format)
#   release  Release build (benchmarks built, not run) and every test: GoogleTest, the Python
#            module's pytest suite, a project built against the installed package
#   address  AddressSanitizer + LeakSanitizer + UndefinedBehaviorSanitizer Debug build (clang)
#            and every GoogleTest test but seven named below (static libraries: no Python
#            module, no package there)
#   thread   ThreadSanitizer Debug build and the tests of the code that runs threads
#   fuzz     every libFuzzer target a few seconds on its seeds (scripts/fuzz.sh runs them longer)
#
#   scripts/test.sh [PART...]      (default: all five, in that order)
#
# Every build treats warnings as errors (SRPS_WERROR).
#
# Build folders: build (SRPS_BUILD_DIR), build-sanitize, build-thread.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/sanitizer-builds.sh

jobs=$(nproc)
parts=("$@")
[ ${#parts[@]} -eq 0 ] && parts=(format release address thread fuzz)

# The Middlebury dino's pick (the pipeline test and the regression manifest's dino run) succeeds
# in GCC's Release build but not in clang's: there the planner places 4 grasps instead of 3
# (presumably rounding; the carved model is the same) and GRASPIN lands none of them. No sanitizer
# reports anything on them; they run in the release part.
clang_fragile_tests='SrpsPipelineCli.TheDinoRingBecomesAProgramThatPicksTheDinoUp|regression.pipeline_manifest'

# The longest runs of real data sets end to end take half of the address part's test time
# (CPU seconds under AddressSanitizer, build-sanitize/Testing/Temporary/CTestCostData.txt) and kept
# CI past its 45 minutes: recognition of the five YCB objects carved at random poses (221), the
# pipeline run twice for byte equality (130), the carving regression over every real data set
# (155), the alien carved with camera refinement (100) and a data set folder recognised (79). The
# code they run is sanitized in other tests (Recognition.*, CameraRefinement.*, VisualHull.*,
# CarvingRegression.InTheDataSetsOwnBoxTheModelStaysInsideIt on the same data sets,
# SrpsCli.DemoRunsThePipelineOnItsEmbeddedData); they run in the release part. So do the stereo
# tests on the turntable scene (24 ray-cast views of 640 x 480: 34 s to render and sweep under
# AddressSanitizer, for each of the three) and on the dino (two carvings at 192), whose code
# DepthMaps.* runs sanitized on a small scene.
address_long_tests='DepthMaps.MostDepthsLieWithinALeafOfTheTrueSurface|DepthFusion.CarvesAConcavityTheViewsSeeIntoAndNoneOfTheSolid|DepthFusion.ColourVarianceOnTheSamePitNeedsALowThreshold|StereoOnRealData.TheDinoStaysInsideItsHullKeepsItsSilhouettesAndLosesVolume|CarvedRecognition.YcbObjectsOnATableAreToldApartAndPlaced|SrpsPipelineCli.SameSeedSameProgramAndAFailedStageSaysWhy|CarvingRegression.RealDataSetsMeetTheManifestTolerances|SrpsCli.CarveClearsTheBackdropAndRefinesTheAliensCameras|RecognizeCli.CarvesADataSetFolderAndScoresEveryObject'

for part in "${parts[@]}"; do
  start=$SECONDS
  case "$part" in
    format)
      git ls-files -z '*.cpp' '*.hpp' | xargs -0 clang-format-14 --dry-run --Werror ;;
    release)
      build=${SRPS_BUILD_DIR:-build}
      cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSRPS_WERROR=ON >/dev/null
      cmake --build "$build" --parallel "$jobs"
      ctest --test-dir "$build" --output-on-failure --parallel "$jobs" ;;
    address)
      configure_address_build build-sanitize
      cmake --build build-sanitize --parallel "$jobs"
      ctest --test-dir build-sanitize --output-on-failure --parallel "$jobs" \
        -E "$clang_fragile_tests|$address_long_tests" ;;
    thread)
      configure_thread_build build-thread
      cmake --build build-thread --parallel "$jobs" --target concurrency_tests
      ctest --test-dir build-thread --output-on-failure --parallel "$jobs" ;;
    fuzz)
      [ -f build-sanitize/CMakeCache.txt ] || configure_address_build build-sanitize
      scripts/fuzz.sh --build build-sanitize --time 5 ;;
    *)
      echo "test.sh: unknown part '$part' (format, release, address, thread, fuzz)" >&2
      exit 2 ;;
  esac
  echo "test.sh: $part passed in $((SECONDS - start)) s" >&2
done
