#!/usr/bin/python3
"""The paper's Table 1 beside the model's (docs/validation.md).

Reads the results.csv of the two validation sweeps (sweeps/validation-paper.json, the
`paper-2004` configuration; sweeps/validation-default.json, the defaults) and prints, per
scene, every Table 1 row for every algorithm: the paper's value, the model's under
paper-2004 and under the defaults, each with its ratio to the paper's; then the ratios
Section 6 quotes, the bytes per processed pixel, and the shadow pass's stencil and Z rows
as the golden model's ideal (uncached) accounting counts them. With --charts DIR it also
draws one log-scale bar chart per scene (paper against the model under paper-2004) with
matplotlib (run with /usr/bin/python3), each linked relative to --links-from (default
docs, where the page lives).

  scripts/validation_markdown.py out/validation-paper/results.csv \\
      out/validation-default/results.csv --charts docs/images
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_sweep import fail, number, plt, read_rows, reproducible_svg, save_figure  # noqa: E402

# The paper's Table 1 (MB and M pixels per frame, 1280x1024), by its scene and algorithm.
PAPER = {
    "simple": {
        "bf": [0.54, 0.05, 1.24, None, None, 1.82, 0.28],
        "db": [0.48, 0.05, 1.24, None, None, 1.77, 0.25],
        "h": [0.03, 0.05, 0.02, 0.005, 0.001, 0.10, 0.02],
    },
    "knights": {
        "bf": [48.96, 3.00, 0.82, None, None, 52.78, 25.67],
        "db": [18.65, 3.00, 0.82, None, None, 22.46, 9.78],
        "h": [5.90, 2.93, 0.11, 0.035, 0.43, 9.40, 3.48],
    },
    "amphitheater": {
        "bf": [9.59, 0.97, 0.81, None, None, 11.37, 5.03],
        "db": [9.05, 0.97, 0.81, None, None, 10.82, 4.74],
        "h": [1.66, 0.84, 0.07, 0.19, 0.16, 2.91, 0.94],
    },
    "powerplant": {
        "bf": [4329, 160.3, 1.16, None, None, 4490, 2269],
        "db": [1798, 160.3, 1.16, None, None, 1959, 943],
        "h": [123, 115.1, 0.01, 29.2, 15.1, 283, 99],
    },
}

# Table 1's rows: label, the results.csv columns summed (bytes, or pixels), the divisor.
CLASSES = ["stencil", "z", "lighting", "psv", "delay_stream"]


def dram(*classes):
    """The results.csv columns of the DRAM bytes read and written of these traffic classes."""
    return ["memory.dram.bytes_%s.%s" % (d, c) for c in classes for d in ("read", "written")]


ROWS = [
    ("Stencil BW in shadow pass (MB)", dram("stencil"), 1e6),
    ("Z-buffer BW in shadow pass (MB)", dram("z"), 1e6),
    ("Stencil BW in lighting pass (MB)", dram("lighting"), 1e6),
    ("PSV BW from PSV cache (MB)", dram("psv"), 1e6),
    ("Delay stream BW (MB)", dram("delay_stream"), 1e6),
    ("Total bandwidth (MB)", dram(*CLASSES), 1e6),
    ("#Pixels in shadow pass (M)", ["shadow_pixels_processed"], 1e6),
]
# The golden model's ideal accounting of the same runs (docs/accounting.md): every processed
# pixel's stencil read and written once (1 byte each), every depth read once (4 bytes, 50%
# compressed), every stencil value the lighting pass needs read once, no caches.
IDEAL = [
    ("Stencil BW in shadow pass (MB)", ["shadow_stencil_reads", "shadow_stencil_writes"], 1e6),
    ("Z-buffer BW in shadow pass (MB)", ["shadow_z_reads"], 5e5),
    ("Stencil BW in lighting pass (MB)", ["lighting_stencil_reads"], 1e6),
]
MEASURES = ROWS + IDEAL
STENCIL, TOTAL, PIXELS = 0, 5, 6  # indices into ROWS that the derived tables use
ALGORITHMS = [("bf", "BF"), ("db", "DB"), ("h", "H"), ("hdb", "H+DB")]
OFF = 0.3  # a row this far from the paper's needs its cause shown (docs/validation.md)


def paper_scene(scene):
    return scene[len("paper-"):] if scene.startswith("paper-") else scene


def averages(path):
    """{(scene, algorithm): [value of each of MEASURES, ...]} averaged over the frames of each
    point."""
    needed = ["scene", "algorithm"] + sorted({c for _, cols, _ in MEASURES for c in cols})
    sums, frames = {}, {}
    for r in read_rows(path, needed, []):
        key = (r["scene"], r["algorithm"])
        values = []
        for _, columns, divisor in MEASURES:
            total = 0.0
            for c in columns:
                v = number(r[c])
                if v is None:
                    fail("%s: %s: %r is not a number" % (path, c, r[c]))
                total += v
            values.append(total / divisor)
        old = sums.get(key, [0.0] * len(MEASURES))
        sums[key] = [a + b for a, b in zip(old, values)]
        frames[key] = frames.get(key, 0) + 1
    return {k: [v / frames[k] for v in s] for k, s in sums.items()}


def cell(value):
    if value is None:
        return "-"
    if value == 0:
        return "0"
    return "%.3g" % value if abs(value) < 1000 else "%.0f" % value


def ratio(model, paper):
    if model is None or paper is None or paper == 0:
        return ""
    text = "%.2f" % (model / paper)
    return "**%s**" % text if abs(model / paper - 1) > OFF else text


def scene_table(scene, paper_run, default_run):
    paper = PAPER.get(paper_scene(scene), {})
    lines = [
        "| row | algorithm | paper | model, paper-2004 | ratio | model, defaults | ratio |",
        "|---|---|---|---|---|---|---|",
    ]
    for i, (label, _, _) in enumerate(ROWS):
        for key, name in ALGORITHMS:
            p = paper.get(key, [None] * len(ROWS))[i]
            m = paper_run.get((scene, key), [None] * len(ROWS))[i]
            d = default_run.get((scene, key), [None] * len(ROWS))[i]
            if p is None and not m and not d:
                continue  # a row the algorithm does not have (BF's PSV traffic)
            lines.append(
                "| %s | %s | %s | %s | %s | %s | %s |"
                % (label, name, cell(p), cell(m), ratio(m, p), cell(d), ratio(d, p))
            )
    return "\n".join(lines)


def quotient(values, base, index):
    """values[base][index] over values["h"][index], as text; empty when either is missing."""
    a, b = values.get(base), values.get("h")
    if not a or not b or a[index] is None or not b[index]:
        return ""
    return "%.2f" % (a[index] / b[index])


def claims_table(scenes, paper_run, default_run):
    """Section 6's ratios: BF and DB over H, bandwidth and pixels."""
    lines = [
        "| scene | ratio | paper | model, paper-2004 | model, defaults |",
        "|---|---|---|---|---|",
    ]
    for scene in scenes:
        paper = PAPER.get(paper_scene(scene), {})
        model = {k: paper_run.get((scene, k)) for k, _ in ALGORITHMS}
        default = {k: default_run.get((scene, k)) for k, _ in ALGORITHMS}
        for base in ("bf", "db"):
            for what, index in (("bandwidth", TOTAL), ("pixels", PIXELS)):
                lines.append(
                    "| %s | %s, %s / H | %s | %s | %s |"
                    % (
                        scene,
                        what,
                        base.upper(),
                        quotient(paper, base, index),
                        quotient(model, base, index),
                        quotient(default, base, index),
                    )
                )
    return "\n".join(lines)


def per_pixel(values, row):
    """Bytes of a row per processed pixel (MB over M pixels), as text."""
    if not values or values[row] is None or not values[PIXELS]:
        return ""
    return "%.2f" % (values[row] / values[PIXELS])


def per_pixel_table(scenes, paper_run, default_run):
    """Total and shadow-pass stencil bytes per processed pixel: Section 6's "less than three
    bytes per pixel", and the stencil row's granularity."""
    lines = [
        "| scene | algorithm | bytes / pixel | paper | model, paper-2004 | model, defaults |",
        "|---|---|---|---|---|---|",
    ]
    for scene in scenes:
        paper = PAPER.get(paper_scene(scene), {})
        for key, name in ALGORITHMS:
            for what, row in (("total", TOTAL), ("shadow-pass stencil", STENCIL)):
                lines.append(
                    "| %s | %s | %s | %s | %s | %s |"
                    % (
                        scene,
                        name,
                        what,
                        per_pixel(paper.get(key), row),
                        per_pixel(paper_run.get((scene, key)), row),
                        per_pixel(default_run.get((scene, key)), row),
                    )
                )
    return "\n".join(lines)


def ideal_table(scenes, paper_run):
    """The stencil and Z rows: the paper's, the golden model's ideal accounting of the
    paper-2004 runs, and the bytes those runs moved through the caches."""
    lines = [
        "| scene | row | algorithm | paper | golden, ideal | ratio | model, paper-2004 | ratio |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for scene in scenes:
        paper = PAPER.get(paper_scene(scene), {})
        for offset, (label, _, _) in enumerate(IDEAL):
            row = [r[0] for r in ROWS].index(label)
            for key, name in ALGORITHMS:
                values = paper_run.get((scene, key))
                if not values:
                    continue
                p = paper.get(key, [None] * len(ROWS))[row]
                ideal, model = values[len(ROWS) + offset], values[row]
                lines.append(
                    "| %s | %s | %s | %s | %s | %s | %s | %s |"
                    % (scene, label, name, cell(p), cell(ideal), ratio(ideal, p), cell(model),
                       ratio(model, p))
                )
    return "\n".join(lines)


def chart(scene, paper_run, directory):
    reproducible_svg(plt)
    paper = PAPER.get(paper_scene(scene), {})
    labels, paper_values, model_values = [], [], []
    for i, (label, _, _) in enumerate(ROWS):
        for key, name in ALGORITHMS[:3]:
            p = paper.get(key, [None] * len(ROWS))[i]
            m = paper_run.get((scene, key), [None] * len(ROWS))[i]
            if p is None or not m:
                continue
            labels.append("%s %s" % (label.split(" (")[0], name))
            paper_values.append(p)
            model_values.append(m)
    fig, ax = plt.subplots(figsize=(10, 4.5))
    x = range(len(labels))
    ax.bar([i - 0.2 for i in x], paper_values, width=0.4, label="paper (Table 1)")
    ax.bar([i + 0.2 for i in x], model_values, width=0.4, label="model, paper-2004")
    ax.set_yscale("log")
    ax.set_xticks(list(x))
    ax.set_xticklabels(labels, rotation=70, ha="right", fontsize=7)
    ax.set_ylabel("MB or M pixels per frame")
    ax.set_title("%s: the paper's Table 1 against the model" % scene)
    ax.legend()
    fig.tight_layout()
    os.makedirs(directory, exist_ok=True)
    base = os.path.join(directory, "validation-%s" % scene)
    save_figure(fig, base, dpi=80)
    plt.close(fig)
    return base + ".png"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("paper_results", help="results.csv of sweeps/validation-paper.json")
    parser.add_argument("default_results", help="results.csv of sweeps/validation-default.json")
    parser.add_argument("--charts", help="directory for one bar chart per scene")
    parser.add_argument(
        "--links-from",
        default="docs",
        help="directory the printed page will live in; chart links are relative to it",
    )
    args = parser.parse_args()
    paper_run = averages(args.paper_results)
    default_run = averages(args.default_results)
    scenes = []
    for scene, _ in list(paper_run) + list(default_run):
        if scene not in scenes:
            scenes.append(scene)
    for scene in scenes:
        print("### %s\n" % scene)
        print(scene_table(scene, paper_run, default_run))
        if args.charts:
            image = chart(scene, paper_run, args.charts)
            print("\n![%s](%s)" % (scene, os.path.relpath(image, args.links_from)))
        print()
    print("### Section 6's ratios\n")
    print(claims_table(scenes, paper_run, default_run))
    print("\n### Bytes per processed pixel\n")
    print(per_pixel_table(scenes, paper_run, default_run))
    print("\n### The golden model's ideal accounting\n")
    print(ideal_table(scenes, paper_run))


if __name__ == "__main__":
    main()
