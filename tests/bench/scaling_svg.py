#!/usr/bin/env python3
"""Writes docs/images/scaling.svg (log-log time vs N) from the numbers of run.sh.
Usage: scaling_svg.py out.svg "label:N=t,N=t,..." ["label:..."]   (t in seconds)
No plotting library: the SVG is written by hand."""
import math, sys

W, H, L, R, T, B = 640, 420, 70, 170, 30, 50
COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd"]

def main():
    out = sys.argv[1]
    series = []
    for arg in sys.argv[2:]:
        label, pts = arg.split(":", 1)
        series.append((label, [(float(a), float(b)) for a, b in (p.split("=") for p in pts.split(","))]))
    xs = [x for _, s in series for x, _ in s]
    ys = [y for _, s in series for _, y in s]
    x0, x1 = math.floor(math.log10(min(xs))), math.ceil(math.log10(max(xs)))
    y0, y1 = math.floor(math.log10(min(ys))), math.ceil(math.log10(max(ys)))
    px = lambda x: L + (math.log10(x) - x0) / (x1 - x0) * (W - L - R)
    py = lambda y: H - B - (math.log10(y) - y0) / (y1 - y0) * (H - T - B)
    o = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="12">',
         f'<rect width="{W}" height="{H}" fill="white"/>']
    for e in range(x0, x1 + 1):
        X = px(10 ** e)
        o.append(f'<line x1="{X:.1f}" y1="{T}" x2="{X:.1f}" y2="{H-B}" stroke="#ddd"/>')
        o.append(f'<text x="{X:.1f}" y="{H-B+16}" text-anchor="middle">1e{e}</text>')
    for e in range(y0, y1 + 1):
        Y = py(10 ** e)
        o.append(f'<line x1="{L}" y1="{Y:.1f}" x2="{W-R}" y2="{Y:.1f}" stroke="#ddd"/>')
        o.append(f'<text x="{L-6}" y="{Y+4:.1f}" text-anchor="end">1e{e} s</text>')
    o.append(f'<rect x="{L}" y="{T}" width="{W-L-R}" height="{H-T-B}" fill="none" stroke="black"/>')
    o.append(f'<text x="{(L+W-R)/2}" y="{H-12}" text-anchor="middle">samples N</text>')
    o.append(f'<text x="14" y="{(T+H-B)/2}" text-anchor="middle" transform="rotate(-90 14 {(T+H-B)/2})">process CPU time</text>')
    # slope-1 guide (linear cost) through the first point of the first series
    gx, gy = series[0][1][0]
    o.append(f'<line x1="{px(gx):.1f}" y1="{py(gy):.1f}" x2="{px(10**x1):.1f}" y2="{py(gy*10**x1/gx):.1f}" '
             'stroke="#999" stroke-dasharray="4 4"/>')
    for k, (label, s) in enumerate(series):
        c = COLORS[k % len(COLORS)]
        o.append('<polyline fill="none" stroke="%s" stroke-width="2" points="%s"/>' % (c, " ".join(f"{px(x):.1f},{py(y):.1f}" for x, y in s)))
        for x, y in s:
            o.append(f'<circle cx="{px(x):.1f}" cy="{py(y):.1f}" r="3" fill="{c}"/>')
        o.append(f'<line x1="{W-R+10}" y1="{T+14+18*k}" x2="{W-R+30}" y2="{T+14+18*k}" stroke="{c}" stroke-width="2"/>')
        o.append(f'<text x="{W-R+34}" y="{T+18+18*k}">{label}</text>')
    o.append(f'<line x1="{W-R+10}" y1="{T+14+18*len(series)}" x2="{W-R+30}" y2="{T+14+18*len(series)}" stroke="#999" stroke-dasharray="4 4"/>')
    o.append(f'<text x="{W-R+34}" y="{T+18+18*len(series)}">linear in N</text>')
    o.append("</svg>")
    open(out, "w").write("\n".join(o) + "\n")

main()
