#!/bin/sh
# Regenerates every picture of docs/user-guide.md, docs/gui.md and README.md with the program
# itself (`gyroprint --screenshot`, default settings, bundled demo recordings).
#   docs/make-pictures.sh [path/to/gyroprint]      (default: build/app/gui/gyroprint)
# Without $DISPLAY it starts its own Xvfb (display :97, or $GYROPRINT_PICTURES_DISPLAY).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
gui=${1:-$root/build/app/gui/gyroprint}
out=$here/images
demo=$root/resources/demo
[ -x "$gui" ] || { echo "make-pictures: $gui not found (build first, or pass the path)" >&2; exit 1; }
mkdir -p "$out"
xvfb_pid=
if [ -z "${DISPLAY:-}" ]; then
    d=${GYROPRINT_PICTURES_DISPLAY:-97}
    Xvfb ":$d" -screen 0 1920x1200x24 >/dev/null 2>&1 &
    xvfb_pid=$!
    trap 'kill "$xvfb_pid" 2>/dev/null || true' EXIT INT TERM
    export DISPLAY=":$d"
    sleep 1
fi
export QT_XCB_GL_INTEGRATION=${QT_XCB_GL_INTEGRATION:-xcb_glx}

shot() {   # shot NAME ARGS...
    name=$1; shift
    "$gui" "$@" --screenshot "$out/$name.png"
}

# README and docs/gui.md
shot main-window      --demo --view main --level 3
shot compare          --demo
# the window at the sizes people use (docs/gui.md)
shot window-1280x800  "$demo/fog_demo.csv" --size 1280x800
shot window-1920x1080 "$demo/fog_demo.csv" --size 1920x1080
# single panels for docs/user-guide.md, FOG-like demo
shot guide-fog-fingerprint   "$demo/fog_demo.csv"  --view fingerprint  --size 1100x700
shot guide-fog-adev          "$demo/fog_demo.csv"  --view adev         --size 1100x640
shot guide-fog-coefficients  "$demo/fog_demo.csv"  --view coefficients --size 1100x700
shot guide-fog-share         "$demo/fog_demo.csv"  --view share        --size 1100x560
shot guide-fog-imfs          "$demo/fog_demo.csv"  --view imfs --level 1 --size 1100x420
shot guide-fog-table         "$demo/fog_demo.csv"  --view table        --size 1680x720
# MEMS-like demo, the difference surface and the PDF report pages
shot guide-mems-fingerprint  "$demo/mems_demo.csv" --view fingerprint  --size 1100x700
shot guide-mems-adev         "$demo/mems_demo.csv" --view adev         --size 1100x640
shot guide-difference        --demo --view difference --size 1100x700
shot guide-report-page1      "$demo/fog_demo.csv"  --view report  --size 900x1273
shot guide-report-page2      "$demo/fog_demo.csv"  --view report2 --size 900x1273
echo "make-pictures: wrote $(ls "$out"/*.png | wc -l) pictures to $out"
