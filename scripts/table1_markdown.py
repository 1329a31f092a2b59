#!/usr/bin/env python3
"""The Table 1 tables of docs/results.md, from the runs of bench/table1_results.sh.

Usage: scripts/table1_markdown.py [--timing] LT_DIR [AT_DIR]
       scripts/table1_markdown.py --resolutions LT_DIR

LT_DIR (and AT_DIR) hold, per scene and resolution, a directory <scene>-<resolution> with
one run per algorithm, <algorithm>/report.csv and stats.json; the ratios between the
algorithms are computed here from their runs. Prints, per resolution and scene, the paper's rows from the
loosely-timed run with the paper's own values beside them (1280x1024), then the simulated
times and "bound by" verdicts of both timing modes side by side, with both runs' total
bandwidth. With --timing, only the latter. With --resolutions, H against DB at both
resolutions (processed pixels and total bandwidth).
"""

import csv
import json
import pathlib
import sys

SCENES = ["simple", "knights", "amphitheater", "powerplant", "sponza"]
RESOLUTIONS = ["1280x1024", "2048x1536"]
ALGORITHMS = [("bf", "BF"), ("db", "DB"), ("h", "H"), ("hdb", "H+DB")]

# The paper's Table 1 (BF, DB, H), at 1280x1024; "-" where it has no value.
PAPER = {
    "simple": {
        "stencil_shadow_mb": ["0.540", "0.480", "0.030"],
        "z_shadow_mb": ["0.050", "0.050", "0.050"],
        "stencil_lighting_mb": ["1.24", "1.24", "0.020"],
        "psv_mb": ["-", "-", "0.0050"],
        "delay_stream_mb": ["-", "-", "0.0010"],
        "total_mb": ["1.82", "1.77", "0.100"],
        "pixels_m": ["0.280", "0.250", "0.020"],
        "bandwidth_ratio_vs_bf": ["1.00:1", "1.03:1", "17.6:1"],
        "pixels_ratio_vs_bf": ["1.00:1", "1.1:1", "12.7:1"],
        "pixels_ratio_vs_db": ["", "1.00:1", "12.50:1"],
    },
    "knights": {
        "stencil_shadow_mb": ["49.0", "18.6", "5.90"],
        "z_shadow_mb": ["3.00", "3.00", "2.93"],
        "stencil_lighting_mb": ["0.820", "0.820", "0.110"],
        "psv_mb": ["-", "-", "0.035"],
        "delay_stream_mb": ["-", "-", "0.430"],
        "total_mb": ["52.8", "22.5", "9.40"],
        "pixels_m": ["25.7", "9.78", "3.48"],
        "bandwidth_ratio_vs_bf": ["1.00:1", "2.35:1", "5.61:1"],
        "pixels_ratio_vs_bf": ["1.00:1", "2.63:1", "7.38:1"],
        "pixels_ratio_vs_db": ["", "1.00:1", "2.81:1"],
    },
    "amphitheater": {
        "stencil_shadow_mb": ["9.59", "9.05", "1.66"],
        "z_shadow_mb": ["0.970", "0.970", "0.840"],
        "stencil_lighting_mb": ["0.810", "0.810", "0.070"],
        "psv_mb": ["-", "-", "0.190"],
        "delay_stream_mb": ["-", "-", "0.160"],
        "total_mb": ["11.4", "10.8", "2.91"],
        "pixels_m": ["5.03", "4.74", "0.940"],
        "bandwidth_ratio_vs_bf": ["1.00:1", "1.05:1", "3.91:1"],
        "pixels_ratio_vs_bf": ["1.00:1", "1.06:1", "5.35:1"],
        "pixels_ratio_vs_db": ["", "1.00:1", "5.04:1"],
    },
    "powerplant": {
        "stencil_shadow_mb": ["4329", "1798", "123"],
        "z_shadow_mb": ["160", "160", "115"],
        "stencil_lighting_mb": ["1.16", "1.16", "0.010"],
        "psv_mb": ["-", "-", "29.2"],
        "delay_stream_mb": ["-", "-", "15.1"],
        "total_mb": ["4490", "1959", "283"],
        "pixels_m": ["2269", "943", "99.0"],
        "bandwidth_ratio_vs_bf": ["1.00:1", "2.3:1", "16.0:1"],
        "pixels_ratio_vs_bf": ["1.00:1", "2.4:1", "22.9:1"],
        "pixels_ratio_vs_db": ["", "1.00:1", "9.53:1"],
    },
}

ROWS = [
    ("stencil_shadow_mb", "Stencil BW in shadow pass (MB)"),
    ("z_shadow_mb", "Z-buffer BW in shadow pass (MB)"),
    ("stencil_lighting_mb", "Stencil BW in lighting pass (MB)"),
    ("psv_mb", "PSV BW from PSV cache (MB)"),
    ("delay_stream_mb", "Delay stream BW (MB)"),
    ("total_mb", "Total bandwidth (MB)"),
    ("pixels_m", "#Pixels in shadow pass (M)"),
    ("bandwidth_ratio_vs_bf", "Ratio in bandwidth (vs BF)"),
    ("pixels_ratio_vs_bf", "Ratio in #processed pixels (vs BF)"),
    ("pixels_ratio_vs_db", "Ratio in #processed pixels (vs DB)"),
]


def number(v):
    """Three significant digits, whole numbers from 100 on: 0.580, 42.5, 2154."""
    if v == 0:
        return "0"
    return f"{v:.0f}" if abs(v) >= 100 else f"{v:#.3g}".rstrip(".")


def cell(key, v):
    return f"{v:.2f}:1" if "ratio" in key else number(v)


def run(directory, scene, resolution):
    """The runs' report rows and stats by algorithm, with the ratios, or None."""
    d = pathlib.Path(directory) / f"{scene}-{resolution}"
    rows, stats = {}, {}
    for algorithm, _ in ALGORITHMS:
        a = d / algorithm
        if not (a / "report.csv").exists():
            continue
        with open(a / "report.csv", newline="") as f:
            rows[algorithm] = next(r for r in csv.DictReader(f) if r["algorithm"] == algorithm)
        stats[algorithm] = json.loads((a / "stats.json").read_text())["algorithms"][algorithm]
    if not rows:
        return None
    for reference in ("bf", "db"):
        if reference not in rows:
            continue
        for r in rows.values():
            r[f"bandwidth_ratio_vs_{reference}"] = ratio(rows[reference], r, "total_mb")
            r[f"pixels_ratio_vs_{reference}"] = ratio(rows[reference], r, "pixels_m")
    return rows, stats


def ratio(reference, row, key):
    """reference : row, as the report gives it; infinite when the row is zero."""
    value = float(row[key])
    return float(reference[key]) / value if value else float("inf")


def algorithms(rows):
    return [a for a in ALGORITHMS if a[0] in rows]


def table(scene, resolution, lt, at):
    rows, _ = lt
    paper = PAPER.get(scene) if resolution == RESOLUTIONS[0] else None
    algs = algorithms(rows)
    head = ["row"] + [name for _, name in algs]
    if paper:
        head += ["paper BF", "paper DB", "paper H"]
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for key, label in ROWS:
        cells = [cell(key, float(rows[a][key])) for a, _ in algs]
        if paper:
            cells += paper[key]
        out.append(f"| {label} | " + " | ".join(cells) + " |")
    pad = ["", "", ""] if paper else []
    overflows = ["-" if a in ("bf", "db") else rows[a]["overflows"] for a, _ in algs]
    out.append("| Delay-stream overflows (volumes, all frames) | " + " | ".join(overflows + pad) + " |")
    exact = ["yes" if rows[a]["bit_exact"] == "1" else "NO" for a, _ in algs]
    out.append("| Bit-exact against golden | " + " | ".join(exact + pad) + " |")
    out.append("")
    out.append(timing_table(lt, at))
    return "\n".join(out)


def timing_table(lt, at):
    algs = algorithms(lt[0])
    out = ["| timing | " + " | ".join(name for _, name in algs) + " |"]
    out.append("|" + "---|" * (len(algs) + 1))
    modes = [("LT", lt)] + ([("AT", at)] if at else [])

    def cells(r, key, form=lambda v: number(float(v))):
        # "not run" where the mode has no run of the algorithm.
        return " | ".join(form(r[a][key]) if a in r else "not run" for a, _ in algs)

    for mode, (r, s) in modes:
        out.append(f"| {mode}: simulated time per frame (ms) | " + cells(r, "frame_ms") + " |")
        out.append(f"| {mode}: shadow pass per frame (ms) | " + cells(r, "shadow_ms") + " |")
        out.append(f"| {mode}: bound by | " + cells(s, "bound_by", str) + " |")
    if at:
        for mode, (r, _) in modes:
            out.append(f"| {mode}: total bandwidth (MB) | " + cells(r, "total_mb") + " |")
    out.append("")
    for mode, (_, s) in modes:
        for a, name in algs:
            if a in s:
                out.append(f"- {mode} {name}: {s[a]['bound_by']} ({s[a]['bound_by_detail']})")
    return "\n".join(out)


def resolution_table(lt_dir):
    """H against DB at both resolutions: processed pixels and total bandwidth (the paper's
    "20-30% better at 2048x1536")."""
    out = ["| scene | DB / H pixels, " + " | DB / H pixels, ".join(RESOLUTIONS)
           + " | change | DB / H bandwidth, " + " | DB / H bandwidth, ".join(RESOLUTIONS) + " |"]
    out.append("|" + "---|" * (2 * len(RESOLUTIONS) + 2))
    for scene in SCENES:
        runs = [run(lt_dir, scene, r) for r in RESOLUTIONS]
        if any(r is None or not {"db", "h"} <= r[0].keys() for r in runs):
            continue
        pixels = [float(r[0]["db"]["pixels_m"]) / float(r[0]["h"]["pixels_m"]) for r in runs]
        total = [float(r[0]["db"]["total_mb"]) / float(r[0]["h"]["total_mb"]) for r in runs]
        change = f"{100 * (pixels[-1] / pixels[0] - 1):+.0f}%"
        out.append(f"| {scene} | " + " | ".join(number(v) for v in pixels) + f" | {change} | "
                   + " | ".join(number(v) for v in total) + " |")
    return "\n".join(out)


def main(argv):
    if "--resolutions" in argv:
        print(resolution_table(argv[-1]))
        return
    timing_only = "--timing" in argv
    argv = [a for a in argv if a != "--timing"]
    if len(argv) not in (2, 3):
        sys.exit(__doc__)
    lt_dir, at_dir = argv[1], argv[2] if len(argv) == 3 else None
    for resolution in RESOLUTIONS:
        print(f"## {resolution.replace('x', '×')}\n")
        for scene in SCENES:
            lt = run(lt_dir, scene, resolution)
            if lt is None:
                continue
            at = run(at_dir, scene, resolution) if at_dir else None
            print(f"### {scene}\n")
            print(timing_table(lt, at) if timing_only else table(scene, resolution, lt, at))
            print()


if __name__ == "__main__":
    main(sys.argv)
