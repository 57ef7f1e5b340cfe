#!/usr/bin/env bash
# Installs every Debian (bookworm) package srps needs to build, test and run.
# Idempotent: when everything is present it only checks and returns.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev        # linear algebra, poses
  libembree-dev        # BVH ray casting and closest-point queries on meshes
  libqhull-dev         # convex hulls of grasp wrench spaces
  libopencv-dev        # cameras, calibration, images and silhouettes
  libopencv-contrib-dev # ArUco / ChArUco board detection (also pulled in by libopencv-dev)
  libpcl-dev           # point clouds, FPFH features and ICP for recognition
  libfcl-dev           # collision and distance queries (hand, robot links, scene)
  libompl-dev          # sampling-based joint-space path planning for GOIN
  liboctomap-dev       # occupancy octrees of visual hulls and carved models
  libcgal-dev          # self-intersection checks, hole filling and decimation of meshes (header-only)
  nlohmann-json3-dev   # JSON input and output
  libyaml-cpp-dev      # robot, hand and scene descriptions
  libcli11-dev         # command-line parsing
  libtinygltf-dev      # glTF 2.0 (scene.glb) that Blender and other viewers open
  liburdfdom-dev       # the tests read `srps robot urdf` back with ROS's own URDF parser
  pybind11-dev python3-dev python3-numpy # the srps Python module (NumPy arrays in and out)
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-pytest       # the Python module's tests
  clang libclang-rt-14-dev # sanitizer builds of the suite and the libFuzzer targets (tests/fuzz)
  llvm                 # llvm-symbolizer: sanitizer reports with file and line
  clang-format-14      # the format check of scripts/test.sh (.clang-format)
  opencv-doc           # real chessboard images and clouds read in place by tests
  libcgal-demo         # real meshes (data.tar.gz) read in place by tests
  chromium             # headless screenshots: the tests look at report.html as a person does
  libjs-three          # three.js: report.html's 3-D view of scene.glb (copied beside the report)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present" >&2
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}" >&2
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
