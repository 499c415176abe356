#!/usr/bin/env bash
# Regenerates the hicolor PNG icons from the SVG (the PNGs are committed; the build does not run
# this). Uses rsvg-convert when installed (librsvg2-bin), otherwise a small Qt SVG renderer
# (render-png.cpp, built here with the qt6-svg-dev the GUI needs anyway).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
id=io.github.gyroprint.Gyroprint
svg="$here/$id.svg"
sizes=(16 24 32 48 64 128 256 512)
if command -v rsvg-convert >/dev/null; then
  render() { rsvg-convert -w "$1" -h "$1" -o "$2" "$svg"; }
else
  tool="$(mktemp -d)/render-png"
  # shellcheck disable=SC2046  # pkg-config output is a word list on purpose
  g++ -std=c++17 -O1 -fPIC -o "$tool" "$here/render-png.cpp" $(pkg-config --cflags --libs Qt6Svg Qt6Gui)
  render() { "$tool" "$svg" "$1" "$2" 2>/dev/null; }
fi
for s in "${sizes[@]}"; do
  dir="$here/hicolor/${s}x${s}/apps"
  mkdir -p "$dir"
  render "$s" "$dir/$id.png"
done
mkdir -p "$here/hicolor/scalable/apps"
cp "$svg" "$here/hicolor/scalable/apps/$id.svg"
# strip timestamps so regenerating the same SVG gives byte-identical files
if command -v optipng >/dev/null; then optipng -quiet -o2 "$here"/hicolor/*/apps/*.png; fi
echo "render-icons: ${sizes[*]} px written under $here/hicolor"
