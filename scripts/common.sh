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
# scripts/test: the layout check (scripts/check_format, pinned to Debian 12's clang-format 14).
EMONAV_LINT_PACKAGES=(clang-format)
# scripts/fuzz: clang with libFuzzer and the sanitizer runtimes.
EMONAV_FUZZ_PACKAGES=(clang libclang-rt-14-dev)
# ROS 1 (Debian 12's ros_comm 1.15): the ros/ package (catkin, message generation, the nodes' libraries),
# `emonav legs --bag` (librosbag) and the rostests (master, rostest, rospy and the message modules).
EMONAV_ROS_PACKAGES=(libroscpp-dev librosbag-dev libstd-msgs-dev libgeometry-msgs-dev libsensor-msgs-dev
                     libnav-msgs-dev libvisualization-msgs-dev libdiagnostic-msgs-dev libros-rosgraph-msgs-dev
                     libtf2-ros-dev libtf2-geometry-msgs-dev catkin ros-message-generation python3-genmsg
                     python3-gencpp ros-std-msgs ros-geometry-msgs ros-rosgraph-msgs ros-diagnostic-msgs ros-core
                     python3-rosmaster python3-roslaunch python3-rostest python3-rospy python3-rosbag
                     python3-std-msgs python3-geometry-msgs python3-sensor-msgs python3-nav-msgs
                     python3-diagnostic-msgs python3-visualization-msgs python3-rosgraph-msgs python3-tf2-msgs
                     python3-yaml)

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

# emonav_ensure_localhost: roslaunch resolves the name "localhost" for every local process. A Debian
# install has it in /etc/hosts; a bare chroot or container may have no /etc/hosts at all. Adds the
# standard loopback line (as root) only when the name does not resolve; otherwise says what is missing.
emonav_ensure_localhost() {
  getent hosts localhost >/dev/null 2>&1 && return 0
  if [ "$(id -u)" -eq 0 ]; then
    echo "emonav: 'localhost' does not resolve; adding '127.0.0.1 localhost' to /etc/hosts (roslaunch needs it)"
    printf '127.0.0.1\tlocalhost\n::1\tlocalhost ip6-localhost ip6-loopback\n' >>/etc/hosts
  else
    echo "emonav: 'localhost' does not resolve; add '127.0.0.1 localhost' to /etc/hosts (roslaunch needs it)" >&2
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

# emonav_build_ros BUILD_DIR ROS_BUILD_DIR: stages an install of the emonav build in BUILD_DIR/ros-prefix,
# then configures and builds the ros/ package against it in ROS_BUILD_DIR (a catkin devel space there).
emonav_build_ros() {
  local build="$1" ros_build="$2"
  rm -rf "$build/ros-prefix"
  cmake --install "$build" --prefix "$build/ros-prefix" >/dev/null
  cmake -S "$EMONAV_ROOT/ros" -B "$ros_build" -DCMAKE_BUILD_TYPE=Release -DEMONAV_ROS_WERROR=ON \
    -DCMAKE_PREFIX_PATH="$EMONAV_ROOT/$build/ros-prefix" >/dev/null
  cmake --build "$ros_build" -j "$EMONAV_JOBS"
}
