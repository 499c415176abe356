#!/usr/bin/env bash
# Installs the Gyroprint .deb and checks that it runs: gyroprint-cli --version, a noise and an
# emdav run on the installed demo recording, `xvfb-run gyroprint --demo --screenshot`, and the
# desktop integration files (MIME database, icon, desktop entry).
#
#   packaging/test-deb.sh [--chroot DIR | --host] [--keep] [path/to/gyroprint_*.deb]
#
# --chroot DIR (default: a new directory under /var/tmp): a clean Debian 12 (bookworm, minbase)
#   root, then `apt install ./gyroprint_*.deb` inside it: the package's dependencies must be
#   right for it to run. Needs root, debootstrap and network access to deb.debian.org.
#   The root is deleted afterwards unless --keep.
#   Cache (GYROPRINT_DEB_CACHE, default /var/cache/gyroprint-deb): the pristine debootstrap result
#   as a tarball (made again when older than 7 days or missing) and the downloaded .debs and apt
#   lists. Every run unpacks the pristine tarball into an empty directory, so a run never sees
#   what an earlier run installed; only downloads are reused. GYROPRINT_DEB_CACHE=none: no cache.
# --host: `apt-get install ./gyroprint_*.deb` on this machine, removed again unless --keep.
# The screenshot is copied next to the .deb (deb-screenshot.png).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
mode=chroot
dir=""
keep=0
deb=""
while [ $# -gt 0 ]; do
  case "$1" in
    --chroot) mode=chroot; dir="$2"; shift 2 ;;
    --host) mode=host; shift ;;
    --keep) keep=1; shift ;;
    -h|--help) sed -n '2,18p' "$0"; exit 0 ;;
    *) deb="$1"; shift ;;
  esac
done
if [ -z "$deb" ]; then
  deb="$(ls -t "$root"/build-deb/gyroprint_*.deb 2>/dev/null | head -1 || true)"
fi
[ -f "$deb" ] || { echo "test-deb: no .deb (run packaging/build-deb.sh first)" >&2; exit 2; }
deb="$(cd "$(dirname "$deb")" && pwd)/$(basename "$deb")"
[ "$(id -u)" -eq 0 ] || { echo "test-deb: needs root (apt-get install / chroot)" >&2; exit 2; }
shot_out="$(dirname "$deb")/deb-screenshot.png"
mkdir -p "$(dirname "$shot_out")"
echo "test-deb: $deb ($mode)"

# The checks, run as a script inside the target system. $1 = where to write the screenshot.
checks='
set -euo pipefail
shot="$1"
echo "--- gyroprint-cli --version"; gyroprint-cli --version
echo "--- gyroprint --version"; QT_QPA_PLATFORM=offscreen gyroprint --version
echo "--- noise on the installed demo recording"
test -s /usr/share/gyroprint/demo/fog_demo.csv
gyroprint-cli noise /usr/share/gyroprint/demo/fog_demo.csv | tee /tmp/gyroprint-deb-noise.json
grep -q "\"N_deg_per_sqrt_h\": *[0-9]" /tmp/gyroprint-deb-noise.json
gyroprint-cli noise /usr/share/gyroprint/demo/mems_demo.csv --format kalibr
echo "--- emdav on the installed demo recording"
gyroprint-cli emdav /usr/share/gyroprint/demo/fog_demo.csv --output /tmp/gyroprint-deb-emdav
cat /tmp/gyroprint-deb-emdav/coefficients.csv
echo "--- xvfb-run gyroprint --demo --screenshot"
rm -f "$shot"
xvfb-run -a -s "-screen 0 1920x1200x24" env QT_XCB_GL_INTEGRATION=xcb_glx \
  gyroprint --demo --screenshot "$shot"
test -s "$shot"
head -c 8 "$shot" | od -An -c | grep -q "P   N   G" || { echo "not a PNG: $shot" >&2; exit 1; }
echo "--- desktop integration"
id=io.github.gyroprint.Gyroprint
test -f /usr/share/applications/$id.desktop
test -f /usr/share/metainfo/$id.metainfo.xml
test -f /usr/share/icons/hicolor/scalable/apps/$id.svg
test -f /usr/share/icons/hicolor/48x48/apps/$id.png
if [ -d /usr/share/mime/application ]; then
  # update-mime-database ran through the shared-mime-info trigger
  test -f "/usr/share/mime/application/x-gyroprint-results+hdf5.xml"
  grep -q "x-gyroprint-results+hdf5" /usr/share/mime/globs2
fi
if [ -f /usr/share/applications/mimeinfo.cache ]; then
  grep -q "x-gyroprint-results+hdf5=.*$id.desktop" /usr/share/applications/mimeinfo.cache
fi
echo "test-deb checks: OK"
'

if [ "$mode" = host ]; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y "$deb"
  status=0
  bash -c "$checks" checks /tmp/gyroprint-deb-screenshot.png || status=$?
  [ -f /tmp/gyroprint-deb-screenshot.png ] && cp /tmp/gyroprint-deb-screenshot.png "$shot_out"
  if [ "$keep" -eq 0 ]; then DEBIAN_FRONTEND=noninteractive apt-get remove -y gyroprint; fi
  [ $status -eq 0 ] && echo "test-deb: OK (host)" || echo "test-deb: FAILED (host)" >&2
  exit $status
fi

command -v debootstrap >/dev/null || { echo "test-deb: needs debootstrap (apt-get install debootstrap)" >&2; exit 2; }
cache="${GYROPRINT_DEB_CACHE:-/var/cache/gyroprint-deb}"
[ "$cache" = none ] && cache=""
mirror=http://deb.debian.org/debian
if [ -z "$dir" ]; then dir="$(mktemp -d /var/tmp/gyroprint-deb-root.XXXXXX)"; fi
if [ -e "$dir" ] && [ -n "$(ls -A "$dir" 2>/dev/null)" ]; then
  echo "test-deb: $dir is not empty; give an empty or new directory" >&2; exit 2
fi
mkdir -p "$dir"
mounted=()
cleanup() {
  local busy=0
  for ((i=${#mounted[@]}-1; i>=0; i--)); do
    umount -l "${mounted[$i]}" 2>/dev/null || true
    if mountpoint -q "${mounted[$i]}"; then busy=1; echo "test-deb: still mounted: ${mounted[$i]}" >&2; fi
  done
  if [ "$busy" -eq 1 ]; then echo "test-deb: not deleting $dir (mounts left)" >&2
  elif [ "$keep" -eq 0 ]; then rm -rf --one-file-system "$dir"; else echo "test-deb: kept $dir"; fi
}
trap cleanup EXIT
bootstrap() {  # $1 = target directory
  debootstrap --variant=minbase bookworm "$1" "$mirror"
  cat > "$1/etc/apt/sources.list" <<'SRC'
deb http://deb.debian.org/debian bookworm main
deb http://deb.debian.org/debian bookworm-updates main
deb http://deb.debian.org/debian-security bookworm-security main
SRC
  rm -f "$1"/var/cache/apt/archives/*.deb
}
t0=$(date +%s)
if [ -n "$cache" ]; then
  mkdir -p "$cache/archives/partial" "$cache/lists/partial"
  tarball="$cache/bookworm-minbase.tar"
  if [ ! -s "$tarball" ] || [ -n "$(find "$tarball" -mtime +7)" ]; then
    echo "test-deb: debootstrap bookworm (minbase) -> $tarball"
    fresh="$(mktemp -d /var/tmp/gyroprint-debootstrap.XXXXXX)"
    bootstrap "$fresh"
    tar -C "$fresh" -cf "$tarball.tmp" . && mv "$tarball.tmp" "$tarball"
    rm -rf --one-file-system "$fresh"
  fi
  echo "test-deb: unpacking the pristine root $tarball into $dir"
  tar -C "$dir" -xf "$tarball"
else
  echo "test-deb: debootstrap bookworm (minbase) into $dir"
  bootstrap "$dir"
fi
for m in proc sys dev dev/pts; do
  mkdir -p "$dir/$m"
  case "$m" in
    proc) mount -t proc proc "$dir/proc" ;;
    sys) mount -t sysfs sys "$dir/sys" ;;
    *) mount --bind "/$m" "$dir/$m" ;;
  esac
  mounted+=("$dir/$m")
done
if [ -n "$cache" ]; then
  # Only downloads are shared between runs: .debs (checked by apt against the signed lists) and
  # the lists themselves (refreshed by apt-get update below).
  mount --bind "$cache/archives" "$dir/var/cache/apt/archives"; mounted+=("$dir/var/cache/apt/archives")
  mount --bind "$cache/lists" "$dir/var/lib/apt/lists"; mounted+=("$dir/var/lib/apt/lists")
fi
echo "test-deb: root ready in $(( $(date +%s) - t0 )) s"
cp /etc/resolv.conf "$dir/etc/resolv.conf"
cp "$deb" "$dir/tmp/"
in_root() { chroot "$dir" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root LANG=C.UTF-8 "$@"; }
in_root apt-get update
# Exactly what a user does: `apt install ./gyroprint_*.deb` (Depends and Recommends), then
# xvfb/xauth for the headless run.
# (`apt`, unlike apt-get, deletes downloaded .debs after installing; keep them for the cache.)
in_root bash -c "cd /tmp && DEBIAN_FRONTEND=noninteractive apt install -y -o APT::Keep-Downloaded-Packages=true ./$(basename "$deb")"
in_root env DEBIAN_FRONTEND=noninteractive apt-get install -y xvfb xauth
in_root dpkg -s gyroprint | sed -n '/^Depends/p;/^Recommends/p'
echo "test-deb: installed in $(( $(date +%s) - t0 )) s"
status=0
in_root bash -c "$checks" checks /tmp/deb-screenshot.png || status=$?
[ -f "$dir/tmp/deb-screenshot.png" ] && cp "$dir/tmp/deb-screenshot.png" "$shot_out" && echo "test-deb: screenshot $shot_out"
[ $status -eq 0 ] && echo "test-deb: OK (clean bookworm chroot, $(( $(date +%s) - t0 )) s)" || echo "test-deb: FAILED (chroot)" >&2
exit $status
