#!/usr/bin/env bash
# Installs the Gyroprint .deb and checks that it runs: gyroprint-cli --version, an emdav run on
# the installed demo recording, `xvfb-run gyroprint --demo --screenshot`, and the desktop
# integration files (MIME database, icon, desktop entry).
#
#   packaging/test-deb.sh [--chroot DIR | --host] [--keep] [path/to/gyroprint_*.deb]
#
# --chroot DIR (default, DIR=/var/tmp/gyroprint-deb-root): a clean Debian 12 (bookworm, minbase)
#   made with debootstrap (reused if DIR already holds one), then `apt-get install ./gyroprint_*.deb`
#   inside it: the package's dependencies must be right for it to run. Needs root, debootstrap and
#   network access to deb.debian.org. The root is deleted afterwards unless --keep.
# --host: `apt-get install ./gyroprint_*.deb` on this machine, removed again unless --keep.
# The screenshot is copied to ./build-deb/deb-screenshot.png.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
mode=chroot
dir=/var/tmp/gyroprint-deb-root
keep=0
deb=""
while [ $# -gt 0 ]; do
  case "$1" in
    --chroot) mode=chroot; dir="$2"; shift 2 ;;
    --host) mode=host; shift ;;
    --keep) keep=1; shift ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) deb="$1"; shift ;;
  esac
done
if [ -z "$deb" ]; then
  deb="$(ls -t "$root"/build-deb/gyroprint_*.deb 2>/dev/null | head -1 || true)"
fi
[ -f "$deb" ] || { echo "test-deb: no .deb (run packaging/build-deb.sh first)" >&2; exit 2; }
deb="$(cd "$(dirname "$deb")" && pwd)/$(basename "$deb")"
[ "$(id -u)" -eq 0 ] || { echo "test-deb: needs root (apt-get install / chroot)" >&2; exit 2; }
shot_out="$root/build-deb/deb-screenshot.png"
mkdir -p "$(dirname "$shot_out")"
echo "test-deb: $deb ($mode)"

# The checks, run as a script inside the target system. $1 = where to write the screenshot.
checks='
set -euo pipefail
shot="$1"
echo "--- gyroprint-cli --version"; gyroprint-cli --version
echo "--- gyroprint --version"; QT_QPA_PLATFORM=offscreen gyroprint --version
echo "--- emdav on the installed demo recording"
test -s /usr/share/gyroprint/demo/fog_demo.csv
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
if [ ! -x "$dir/usr/bin/apt-get" ]; then
  echo "test-deb: debootstrap bookworm (minbase) into $dir"
  rm -rf "$dir"
  debootstrap --variant=minbase bookworm "$dir" http://deb.debian.org/debian
  cat > "$dir/etc/apt/sources.list" <<'SRC'
deb http://deb.debian.org/debian bookworm main
deb http://deb.debian.org/debian bookworm-updates main
deb http://deb.debian.org/debian-security bookworm-security main
SRC
fi
mounted=()
cleanup() {
  for ((i=${#mounted[@]}-1; i>=0; i--)); do umount -l "${mounted[$i]}" 2>/dev/null || true; done
  if [ "$keep" -eq 0 ]; then rm -rf --one-file-system "$dir"; else echo "test-deb: kept $dir"; fi
}
trap cleanup EXIT
for m in proc sys dev dev/pts; do
  mkdir -p "$dir/$m"
  case "$m" in
    proc) mount -t proc proc "$dir/proc" ;;
    sys) mount -t sysfs sys "$dir/sys" ;;
    *) mount --bind "/$m" "$dir/$m" ;;
  esac
  mounted+=("$dir/$m")
done
cp /etc/resolv.conf "$dir/etc/resolv.conf"
cp "$deb" "$dir/tmp/"
in_root() { chroot "$dir" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root LANG=C.UTF-8 "$@"; }
in_root apt-get update
# The package with its Depends and Recommends (what `apt install ./gyroprint_*.deb` does), plus
# xvfb/xauth for the headless run.
in_root env DEBIAN_FRONTEND=noninteractive apt-get install -y "/tmp/$(basename "$deb")" xvfb xauth
in_root dpkg -s gyroprint | sed -n '/^Depends/p;/^Recommends/p'
status=0
in_root bash -c "$checks" checks /tmp/deb-screenshot.png || status=$?
[ -f "$dir/tmp/deb-screenshot.png" ] && cp "$dir/tmp/deb-screenshot.png" "$shot_out" && echo "test-deb: screenshot $shot_out"
[ $status -eq 0 ] && echo "test-deb: OK (clean bookworm chroot)" || echo "test-deb: FAILED (chroot)" >&2
exit $status
