#!/usr/bin/env bash
# Builds the Gyroprint .deb with CPack into ./build-deb and validates it:
# appstreamcli validate, desktop-file-validate, lintian (findings explained in docs/packaging.md).
# Needs the packages of packaging/install-deps.sh. Extra arguments go to the CMake configure step.
#
#   packaging/build-deb.sh [CMAKE_ARGS...]   configure + build ./build-deb (tests off), package it
#   packaging/build-deb.sh --tree DIR        package an already built tree (e.g. ./build after
#                                            tests/run.sh, as packaging/ci-package.sh does)
#
# Env: GYROPRINT_DEB_BUILD_DIR (default ./build-deb), JOBS (default nproc).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${GYROPRINT_DEB_BUILD_DIR:-$root/build-deb}"
jobs="${JOBS:-$(nproc)}"
tree=0
if [ "${1:-}" = "--tree" ]; then
  [ -n "${2:-}" ] || { echo "build-deb: --tree needs a build directory" >&2; exit 2; }
  build="$(cd "$2" && pwd)"
  tree=1
  shift 2
fi
id=io.github.gyroprint.Gyroprint

step() { printf '\n== build-deb: %s\n' "$*"; }

step "static checks of the desktop metadata"
appstreamcli validate --no-net --explain "$root/packaging/$id.metainfo.xml"
desktop-file-validate "$root/packaging/$id.desktop"
if command -v xmllint >/dev/null; then xmllint --noout "$root/packaging/mime/$id.xml"; fi

# Debian's hardening flags (packaging/hardening-flags.sh).
# shellcheck source=hardening-flags.sh
. "$root/packaging/hardening-flags.sh"

if [ "$tree" -eq 1 ]; then
  step "package the built tree $build"
  [ -f "$build/CMakeCache.txt" ] || { echo "build-deb: $build is not a CMake build tree" >&2; exit 2; }
  # The tree must be a Release build with the hardening flags (packaging/build.sh makes it so);
  # otherwise lintian would report hardening-* for binaries CI did not build for packaging.
  grep -q '^CMAKE_BUILD_TYPE:STRING=Release$' "$build/CMakeCache.txt" ||
    { echo "build-deb: $build is not a Release build (see packaging/build.sh)" >&2; exit 2; }
  grep -q '^CMAKE_CXX_FLAGS:STRING=.*-D_FORTIFY_SOURCE=2' "$build/CMakeCache.txt" ||
    { echo "build-deb: $build lacks Debian's hardening flags (configure it with packaging/build.sh)" >&2; exit 2; }
  cmake --build "$build" --parallel "$jobs"   # no-op when tests/run.sh just built it
else
  step "configure + build ($build)"
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF \
    -DGYROPRINT_BUILD_BENCH=OFF -DCMAKE_INSTALL_PREFIX=/usr "${GYROPRINT_HARDENING_ARGS[@]}" "$@"
  cmake --build "$build" --parallel "$jobs"
fi

if [ ! -x "$build/app/gui/gyroprint" ]; then
  echo "build-deb: warning: no GUI binary ($build/app/gui/gyroprint): the package has only gyroprint-cli" >&2
fi

step "cpack"
rm -f "$build"/gyroprint_*.deb
(cd "$build" && cpack -G DEB)
deb="$(ls "$build"/gyroprint_*.deb)"
echo "build-deb: $deb"

step "package contents"
dpkg-deb --info "$deb"
dpkg-deb --contents "$deb"

step "validate installed metadata (from the package)"
stage="$(mktemp -d)"
trap 'rm -rf "$stage"' EXIT
dpkg-deb -x "$deb" "$stage"
if [ -e "$stage/usr/share/applications/$id.desktop" ]; then
  desktop-file-validate "$stage/usr/share/applications/$id.desktop"
  appstreamcli validate --no-net "$stage/usr/share/metainfo/$id.metainfo.xml"
fi
for f in "$stage"/usr/bin/*; do file "$f"; done

step "copyright file (DEP-5, MIT text = LICENSE)"
copyright="$stage/usr/share/doc/gyroprint/copyright"
head -1 "$copyright" | grep -qx 'Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/' ||
  { echo "build-deb: $copyright is not machine-readable (DEP-5 Format line)" >&2; exit 1; }
# The stand-alone "License: MIT" paragraph, unindented (" ." = empty line), must be LICENSE
# without its title line.
if ! diff <(awk '/^License: MIT$/ && prev == "" {on=1; next} on && /^ / {l=substr($0, 2); print (l == "." ? "" : l); next} on {exit} {prev=$0}' "$copyright") \
          <(tail -n +3 "$root/LICENSE"); then
  echo "build-deb: the MIT text in $copyright differs from LICENSE" >&2; exit 1
fi
echo "copyright: DEP-5, License: MIT matches LICENSE"

step "lintian"
# Every finding fails (error, warning, info): fix it, or add an override with its reason to an
# installed usr/share/lintian/overrides/gyroprint (docs/packaging.md). None is needed today.
lintian --info --display-info --pedantic --fail-on error,warning,info "$deb"
echo "build-deb: OK: $deb"
