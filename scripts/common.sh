# Shared by scripts/demo, scripts/test and scripts/bench: dependency check/installation and configuration.
# Sourced, not run.
set -euo pipefail
EMONAV_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
EMONAV_JOBS="${EMONAV_JOBS:-$(nproc 2>/dev/null || echo 2)}"

# Debian 12 packages the build needs, and the bench-only peers.
EMONAV_PACKAGES=(cmake g++ make pkg-config libeigen3-dev libfcl-dev libccd-dev libbox2d-dev catch2
                 libyaml-cpp-dev libcli11-dev nlohmann-json3-dev)
EMONAV_BENCH_PACKAGES=(libopencv-dev libboost-graph-dev)
# CMake arguments that keep the bench peers out of a build even where they are installed (scripts/test),
# and that make their absence an error (scripts/bench).
EMONAV_NO_BENCH_PEERS=(-DCMAKE_DISABLE_FIND_PACKAGE_OpenCV=ON -DCMAKE_DISABLE_FIND_PACKAGE_Boost=ON
                       -DEMONAV_REQUIRE_BENCH_PEERS=OFF)
EMONAV_WITH_BENCH_PEERS=(-DCMAKE_DISABLE_FIND_PACKAGE_OpenCV=OFF -DCMAKE_DISABLE_FIND_PACKAGE_Boost=OFF
                         -DEMONAV_REQUIRE_BENCH_PEERS=ON)
# The Slurm test of the sharded study (tests/slurm/study_slurm_test.sh): a single-node cluster.
EMONAV_SLURM_PACKAGES=(slurm-wlm munge)
# scripts/test: the replay page's browser test (headless Chromium driven by a Python standard-library
# script; DejaVu fonts so that text renders on a bare system; unshare from util-linux for the network-less
# namespace).
EMONAV_BROWSER_PACKAGES=(chromium python3 fonts-dejavu-core util-linux)
# scripts/fuzz: clang with libFuzzer and the sanitizer runtimes.
EMONAV_FUZZ_PACKAGES=(clang libclang-rt-14-dev)

# Installs whichever of the named packages is missing: with apt-get when root, otherwise prints the exact
# command to run and stops.
emonav_ensure_packages() {
  local missing=()
  local pkg
  for pkg in "$@"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  if [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null; then
    echo "emonav: installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  else
    echo "emonav: missing packages: ${missing[*]}" >&2
    echo "emonav: install them with:  sudo apt-get install -y ${missing[*]}" >&2
    exit 1
  fi
}

# emonav_configure BUILD_DIR [cmake args...]
emonav_configure() {
  local dir="$1"; shift
  cmake -S "$EMONAV_ROOT" -B "$dir" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
}

emonav_build() {
  cmake --build "$1" -j "$EMONAV_JOBS"
}
