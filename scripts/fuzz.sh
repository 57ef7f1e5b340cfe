#!/usr/bin/env bash
# Runs the libFuzzer targets of tests/fuzz, each on its seed corpus, and prints per target the
# executions, the corpus size and the outcome. Exits non-zero when any target finds a crash, a
# leak, a timeout or an out-of-memory; the input that found it is left as crash-*, leak-*,
# timeout-* or oom-* in the build folder's fuzz-findings/.
#
#   scripts/fuzz.sh [--build DIR] [--time SECONDS] [--seed N] [TARGET...]
#
# --build  a clang build with SRPS_BUILD_FUZZERS=ON (default build-fuzz: AddressSanitizer and
#          UndefinedBehaviorSanitizer, every library instrumented for coverage; configured when
#          missing). scripts/test.sh's smoke run uses build-sanitize, whose libraries carry no coverage.
# --time   seconds per target (default 60); targets run side by side, one per core
# --seed   libFuzzer's random seed (default 1: the same run twice mutates alike)
# TARGET   fuzz_program, fuzz_mesh_ply, ... (default: all)
#
# Seeds: tests/fuzz/seeds/<target>/ (binary ones as base64 text, *.b64), the files of data/
# each target reads, the small meshes of libcgal-demo and the camera files of opencv-doc. What a
# run adds to the corpus is kept in the build folder (fuzz-corpus/<target>/) for the next run.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/sanitizer-builds.sh

build=build-fuzz
seconds=60
seed=1
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=$2; shift 2 ;;
    --time) seconds=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    -h|--help) sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "fuzz.sh: unknown option $1" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done

if [ ! -f "$build/CMakeCache.txt" ]; then configure_fuzz_build "$build"; fi
cmake --build "$build" --target fuzzers --parallel "$(nproc)" >/dev/null
if [ ${#targets[@]} -eq 0 ]; then
  mapfile -t targets < <(cd "$build/bin" && ls fuzz_* | sort)
fi

# The seed folders of one target: its own seeds and the real files that fit it.
cgal_meshes="$build/fuzz-corpus/cgal"
if [ ! -d "$cgal_meshes" ] && [ -f /usr/share/doc/libcgal-dev/data.tar.gz ]; then
  mkdir -p "$cgal_meshes"
  tar -xzf /usr/share/doc/libcgal-dev/data.tar.gz -C "$cgal_meshes" --wildcards 'data/meshes/*'
fi
seed_folder() {
  local target=$1 seeds="$build/fuzz-seeds/$1"
  rm -rf "$seeds"
  mkdir -p "$seeds"
  cp tests/fuzz/seeds/"${target#fuzz_}"/* "$seeds"/ 2>/dev/null || true
  # Binary seeds are kept as base64 text (name.b64) and decoded here.
  for encoded in "$seeds"/*.b64; do
    [ -e "$encoded" ] || continue
    base64 -d "$encoded" > "${encoded%.b64}" && rm "$encoded"
  done
  case "$target" in
    fuzz_program) cp data/programs/*.srps "$seeds"/ ;;
    fuzz_scene) cp data/scenes/*.yaml "$seeds"/ ;;
    fuzz_robot) cp data/robots/puma560.yaml "$seeds"/ ;;
    fuzz_hand) cp data/robots/hand.yaml "$seeds"/ ;;
    fuzz_mesh_off | fuzz_mesh_ply)
      if [ -d "$cgal_meshes" ]; then
        find "$cgal_meshes" -name "*.${target#fuzz_mesh_}" -size -12k -exec cp {} "$seeds"/ \;
      fi ;;
    fuzz_camera_yaml)
      for f in aruco/tutorial_camera_params.yml data/calibration.yml data/intrinsics.yml data/left_intrinsics.yml; do
        [ -f "/usr/share/doc/opencv-doc/examples/$f" ] && cp "/usr/share/doc/opencv-doc/examples/$f" "$seeds/$(basename "$f")"
      done ;;
  esac
  echo "$seeds"
}

findings="$build/fuzz-findings"
logs="$build/fuzz-logs"
mkdir -p "$findings" "$logs"
run_one() {
  local target=$1 corpus="$build/fuzz-corpus/$1" seeds
  seeds=$(seed_folder "$target")
  mkdir -p "$corpus"
  # Leaks are findings; a unit slower than 10 s or past 2 GB is a timeout or out-of-memory finding.
  if "$build/bin/$target" "$corpus" "$seeds" -max_total_time="$seconds" -seed="$seed" -timeout=10 -rss_limit_mb=2048 \
       -max_len=16384 -print_final_stats=1 -artifact_prefix="$findings/$target-" >"$logs/$target.log" 2>&1; then
    outcome=ok
  else
    outcome=FOUND
  fi
  local runs
  runs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$logs/$target.log" | tail -1 | awk '{print $2}')
  printf '%-36s %12s executions %6s units  %s\n' "$target" "${runs:-?}" "$(ls "$corpus" | wc -l)" "$outcome"
  [ "$outcome" = ok ]
}
export -f run_one seed_folder
export build seconds seed findings logs cgal_meshes

status=0
printf '%s\n' "${targets[@]}" | xargs -P "$(nproc)" -I{} bash -c 'run_one {}' || status=1
if [ $status -ne 0 ]; then
  echo "fuzz.sh: findings in $findings; logs in $logs" >&2
fi
exit $status
