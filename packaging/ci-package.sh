#!/usr/bin/env bash
# CI: the package step, run after ./tests/run.sh has built and tested ./build (Release, with
# Debian's hardening flags: packaging/build.sh). Builds the .deb from that tree with CPack
# (dpkg-shlibdeps), validates it (appstreamcli, desktop-file-validate, the DEP-5 copyright,
# lintian failing on any error, warning or info: packaging/build-deb.sh), installs it into a clean
# Debian 12 root with `apt install ./gyroprint_*.deb` and runs gyroprint-cli --version,
# gyroprint-cli noise / emdav on the installed demo recordings and
# `gyroprint --demo --screenshot` under Xvfb (packaging/test-deb.sh). Needs root and network.
#
#   packaging/ci-package.sh            # GYROPRINT_BUILD_DIR (default ./build) as tests/run.sh
#
# Env: GYROPRINT_DEB_CACHE (default /var/cache/gyroprint-deb; "none" = no cache): the pristine
# debootstrap tarball and apt downloads, reused between runs (test-deb.sh). Exit 0 = all passed.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${GYROPRINT_BUILD_DIR:-$root/build}"
t0=$(date +%s)
"$root/packaging/install-deps.sh"
[ -x "$build/app/gyroprint-cli" ] || { echo "ci-package: $build is not built: run ./tests/run.sh first" >&2; exit 2; }
"$root/packaging/build-deb.sh" --tree "$build"
deb="$(ls -t "$build"/gyroprint_*.deb | head -1)"
t1=$(date +%s)
"$root/packaging/test-deb.sh" "$deb"
t2=$(date +%s)
echo "ci-package: OK: $deb (package + validate $((t1 - t0)) s, clean install + runs $((t2 - t1)) s, total $((t2 - t0)) s)"
