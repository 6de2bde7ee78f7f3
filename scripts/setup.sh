#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine: installs what is missing
# (apt-get, non-interactive), configures and builds Release, then
#   scripts/setup.sh demo   runs the main job on the embedded default (the seed
#                           paper's Table 1 sensor), writing into ./demo-out
#   scripts/setup.sh test   runs the whole test suite through ctest
#   scripts/setup.sh build  only installs and builds
#   scripts/setup.sh fuzz   installs clang and libFuzzer, then runs scripts/fuzz.sh
#                           (its own clang build in build-fuzz; FUZZ_SECONDS per target)
# demo, test and build also install the Python module where python3 finds it
# (scripts/install_python_module.sh; docs/python.md).
# Environment: BUILD_DIR (default build), JOBS (default nproc).
set -euo pipefail
mode="${1:-demo}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
build_dir="${BUILD_DIR:-build}"
# ccache keys on paths relative to the checkout, so two clones of one tree share
# their compiled objects (.ci/run builds in a fresh clone).
export CCACHE_BASEDIR="$root"
jobs="${JOBS:-$(nproc)}"

# What the executable and the Python module need (the demo builds only those two).
packages=(build-essential cmake pkg-config ccache
  libeigen3-dev libfftw3-dev libceres-dev libhdf5-dev
  libcli11-dev nlohmann-json3-dev libyaml-cpp-dev libfmt-dev gnuplot-nox
  librosbag-dev libroslz4-dev libbz2-dev libsensor-msgs-dev libstd-msgs-dev libsqlite3-dev liblz4-dev libzstd-dev
  pybind11-dev python3-dev python3-numpy openssl)
# ROS bags in (lib/bag): ROS 1 through librosbag with sensor_msgs, ROS 2 sqlite3
# through libsqlite3, MCAP through third_party/mcap with lz4 and zstd; a ROS 1 bag's
# compressed chunks are checked through libbz2 and roslz4, as librosbag reads them.
# The Python module (python/) is built with Debian's pybind11 for Debian's python3,
# whose numpy it uses. openssl digests the recording (results.json's sha256).
if [ "$mode" != "demo" ]; then
  # The test suite and the benchmarks. The export round trip (tests/consumers) reads
  # our files with the consumers' own parsers: libsdformat (gz-sim), OpenVINS's YamlParser (vendored; Boost.Filesystem) over OpenCV's
  # FileStorage (OpenVINS), PyYAML (Kalibr).
  packages+=(libgtest-dev libgmock-dev libbenchmark-dev libsdformat-dev libopencv-core-dev libboost-filesystem-dev python3-yaml)
fi
if [ "$mode" = "test" ]; then
  # The report is rendered in a real browser and its screenshot checked; results.json is
  # validated against docs/results.schema.json with Debian's python3-jsonschema.
  # The hostile-input probes (tests/hostile) craft recordings with python3-h5py.
  packages+=(chromium imagemagick fonts-dejavu-core python3-jsonschema python3-numpy python3-h5py)
  # The Python module's tests (tests/python, pytest with scipy's chi-square) and
  # the quickstart notebook, executed by nbconvert with its matplotlib figures.
  packages+=(python3-pytest python3-scipy python3-matplotlib python3-ipykernel jupyter-nbconvert jupyter-core
    python3-nbformat)
  # The fleet on MPI ranks (-DSN_MPI=ON, workbench/fleet; docs/fleet.md), tested with mpirun -n 2.
  packages+=(libopenmpi-dev openmpi-bin)
fi
if [ "$mode" = "fuzz" ]; then
  # clang with libFuzzer's runtime (libclang_rt.fuzzer-x86_64.a) for tests/fuzz; 16, as
  # Debian 12's default clang 14 cannot compile libstdc++ 12's <expected>.
  packages+=(clang-16 libclang-rt-16-dev)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -q </dev/null
  $sudo apt-get install -y -q --no-install-recommends "${missing[@]}" </dev/null
fi

# The fuzz targets have their own clang build; the Release build is not needed.
if [ "$mode" = "fuzz" ]; then
  exec scripts/fuzz.sh
fi

config_args=(-DSN_BUILD_TESTS=ON -DSN_BUILD_BENCH=ON)
targets=()
case "$mode" in
  # The demo needs the executable and the Python module only: no test or benchmark is
  # configured or built (a later `setup.sh test` in the same folder turns them on).
  demo) config_args=(-DSN_BUILD_TESTS=OFF -DSN_BUILD_BENCH=OFF); targets=(--target sensornoise sn_python) ;;
  test) config_args+=(-DSN_MPI=ON) ;;
esac
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "${config_args[@]}" ${CMAKE_ARGS:-} </dev/null
cmake --build "$build_dir" -j "$jobs" "${targets[@]}" </dev/null
BUILD_DIR="$build_dir" bash scripts/install_python_module.sh </dev/null

case "$mode" in
  demo)
    out="${DEMO_OUT:-demo-out}"
    if "$build_dir/cli/sensornoise" run --help >/dev/null 2>&1; then
      "$build_dir/cli/sensornoise" run --demo --force -o "$out"
      echo "setup: the report is $out/report.html"
    else
      "$build_dir/cli/sensornoise" simulate --preset table1 --duration 200000 --force -o table1.h5
      "$build_dir/cli/sensornoise" info table1.h5
    fi
    ;;
  test)
    ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" ${CTEST_ARGS:-} </dev/null
    ;;
  build) ;;
  *)
    echo "usage: scripts/setup.sh [demo|test|build|fuzz]" >&2
    exit 2
    ;;
esac
