#!/usr/bin/env bash
# Builds the Gyroprint .deb with CPack into ./build-deb and validates it:
# appstreamcli validate, desktop-file-validate, lintian (findings explained in docs/packaging.md).
# Needs the packages of packaging/install-deps.sh. Extra arguments go to the CMake configure step.
# Env: GYROPRINT_DEB_BUILD_DIR (default ./build-deb), JOBS (default nproc).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${GYROPRINT_DEB_BUILD_DIR:-$root/build-deb}"
jobs="${JOBS:-$(nproc)}"
id=io.github.gyroprint.Gyroprint

step() { printf '\n== build-deb: %s\n' "$*"; }

step "static checks of the desktop metadata"
appstreamcli validate --no-net --explain "$root/packaging/$id.metainfo.xml"
desktop-file-validate "$root/packaging/$id.desktop"
if command -v xmllint >/dev/null; then xmllint --noout "$root/packaging/mime/$id.xml"; fi

# Debian's hardening flags (stack protector, _FORTIFY_SOURCE, RELRO + BIND_NOW; PIE is GCC's
# default), without dpkg's -g -O2 so the Release flags (-O3 -DNDEBUG) stay in charge.
export DEB_BUILD_MAINT_OPTIONS="hardening=+bindnow"
export DEB_CFLAGS_MAINT_STRIP="-g -O2" DEB_CXXFLAGS_MAINT_STRIP="-g -O2"
cppflags="$(dpkg-buildflags --get CPPFLAGS)"
cxxflags="$(dpkg-buildflags --get CXXFLAGS)"
cflags="$(dpkg-buildflags --get CFLAGS)"
ldflags="$(dpkg-buildflags --get LDFLAGS)"

step "configure + build ($build)"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF \
  -DGYROPRINT_BUILD_BENCH=OFF -DCMAKE_INSTALL_PREFIX=/usr \
  "-DCMAKE_C_FLAGS=$cppflags $cflags" "-DCMAKE_CXX_FLAGS=$cppflags $cxxflags" \
  "-DCMAKE_EXE_LINKER_FLAGS=$ldflags" "-DCMAKE_SHARED_LINKER_FLAGS=$ldflags" "$@"
cmake --build "$build" --parallel "$jobs"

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

step "lintian"
# --fail-on error: warnings and infos are reported (and explained in docs/packaging.md), errors fail.
lintian --info --display-info --fail-on error "$deb"
echo "build-deb: OK: $deb"
