#!/usr/bin/env bash
# The one list of Debian 12 packages Gyroprint needs to build, test and run.
# Idempotent: installs only what is missing; runs `apt-get update` at most once.
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build pkg-config git
  # core engine
  libeigen3-dev libtbb-dev libhdf5-dev hdf5-tools libfast-float-dev libcli11-dev
  nlohmann-json3-dev libfmt-dev
  # GUI: Qt6 + VTK 9.1 (embedded through our own QOpenGLWidget, see docs)
  qt6-base-dev qt6-charts-dev libqt6opengl6-dev qt6-svg-dev libgl1-mesa-dev
  libxkbcommon-dev libvtk9-dev mpi-default-dev
  # headless GUI runs, screenshots and tests
  xvfb xauth libgl1-mesa-dri x11-apps imagemagick
  # ROS 2 bags (SQLite) and MCAP chunk compression
  libsqlite3-dev libzstd-dev liblz4-dev
  # tests: gzip fixtures decompressed in-process
  zlib1g-dev
  # tests: batch --shard fan-out through GNU parallel (skipped when absent)
  parallel
  # benchmarks
  libbenchmark-dev
  # reliability: libFuzzer and sanitizer runtimes from Debian's clang
  clang libclang-rt-14-dev
  # packaging: .deb, desktop/AppStream validation
  dpkg-dev file lintian appstream desktop-file-utils libxml2-utils debootstrap
  # packaging/ci-package.sh: chroot bind mounts (mount/umount; mountpoint is util-linux)
  mount
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
