#!/usr/bin/python3
"""Plots a metric of a sweep's results.csv against one of its axes (docs/exploration.md).

One line per algorithm (or per value of --by), the metric averaged over the frames of each
point, written as PNG and SVG. Debian's python3-matplotlib: run with /usr/bin/python3.

  scripts/plot_sweep.py out/psv-cache-size/results.csv --x cache.psv.size_bytes \
      --y memory.dram.bytes_read.psv --logx --logy
"""

import argparse
import csv
import json
import math
import os
import stat
import sys

try:
    import matplotlib
except ImportError:
    print(f"plot_sweep.py: {sys.executable} has no matplotlib; Debian's python3-matplotlib "
          "(scripts/install-deps.sh) installs it for /usr/bin/python3: run "
          "/usr/bin/python3 scripts/plot_sweep.py ...", file=sys.stderr)
    sys.exit(2)

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


# Errors name the script that was run: validation_markdown.py reports through these too.
PROGRAM = os.path.splitext(os.path.basename(sys.argv[0]))[0]


def fail(message):
    print("%s: %s" % (PROGRAM, message), file=sys.stderr)
    sys.exit(2)


def number(text):
    """The finite number a field holds, else None."""
    try:
        value = float(text)
    except (TypeError, ValueError):
        return None
    return value if math.isfinite(value) else None


def reproducible_svg(plt):
    """SVG text stays text, and element ids come from the content, not a random salt."""
    plt.rcParams["svg.fonttype"] = "none"
    plt.rcParams["svg.hashsalt"] = "hsvsim"


def save_figure(fig, out, dpi=None):
    """OUT.png and OUT.svg; no date in the SVG, so the same results give the same bytes."""
    for extension in ("png", "svg"):
        try:
            metadata = {"Date": None} if extension == "svg" else None
            fig.savefig(out + "." + extension, metadata=metadata, dpi=dpi)
        except OSError as e:
            print("%s: %s.%s: %s" % (PROGRAM, out, extension, e.strerror), file=sys.stderr)
            sys.exit(3)


# The largest results.csv read: above a 100,000-point sweep's of one frame and four algorithms
# (about 1.3 kB a row, docs/limits.md).
MAX_RESULTS_BYTES = 2 << 30


def read_table(path, keep=None):
    """The header and rows of a CSV file, read as input: a regular file within the limit, every
    row as long as the header; errors name the file and the line. With `keep`, a row holds
    only those of its columns, so that a wide table costs what is read of it."""
    try:
        info = os.stat(path)
    except OSError as e:
        fail("%s: %s" % (path, e.strerror))
    if not stat.S_ISREG(info.st_mode):
        fail("%s: not a regular file" % path)
    if info.st_size > MAX_RESULTS_BYTES:
        fail("%s: %d bytes, above the limit of %d" % (path, info.st_size, MAX_RESULTS_BYTES))
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            columns = next(reader, [])
            rows = []
            for fields in reader:
                if len(fields) != len(columns):
                    fail("%s:%d: %d fields where the header has %d"
                         % (path, reader.line_num, len(fields), len(columns)))
                row = zip(columns, fields)
                rows.append({c: v for c, v in row if keep is None or c in keep})
    except OSError as e:
        fail("%s: %s" % (path, e.strerror))
    except (csv.Error, UnicodeDecodeError) as e:
        fail("%s: not a CSV table: %s" % (path, e))
    return columns, rows


# Units a column's values can be shown in, by the unit results.csv holds them in: the
# factor that takes a value in the base unit to the shown one. kB and KiB are 1024 bytes (as
# cache sizes are written); MB is 10^6 bytes (as the report's traffic).
CONVERSIONS = {
    "bytes": {"bytes": 1, "B": 1, "kB": 1 / 1024, "KiB": 1 / 1024, "MB": 1e-6,
              "MiB": 1 / 2**20, "GB": 1e-9},
    "ns": {"ns": 1, "us": 1e-3, "ms": 1e-6, "s": 1e-9},
}
MAX_COLUMNS_BYTES = 64 << 20


def read_units(results):
    """{column: unit} from columns.json beside results.csv (the sweep writes it), {} without."""
    path = os.path.join(os.path.dirname(results) or ".", "columns.json")
    try:
        info = os.stat(path)
    except OSError:
        return {}
    if not stat.S_ISREG(info.st_mode) or info.st_size > MAX_COLUMNS_BYTES:
        fail("%s: not a regular file within %d bytes" % (path, MAX_COLUMNS_BYTES))
    try:
        with open(path, encoding="utf-8") as f:
            columns = json.load(f)
    except (OSError, UnicodeDecodeError, ValueError) as e:
        fail("%s: not the sweep's columns.json: %s" % (path, e))
    if not isinstance(columns, dict):
        fail("%s: not the sweep's columns.json: expected an object" % path)
    return {name: c["unit"] for name, c in columns.items()
            if isinstance(c, dict) and isinstance(c.get("unit"), str)}


def scale_for(option, columns, units, shown):
    """The factor that shows `columns` (one unit) in `shown`; 1 without --*-unit."""
    if shown is None:
        return 1.0
    have = {units.get(c) for c in columns}
    if len(have) != 1 or None in have:
        fail("%s %s: the unit of %s is not known (columns.json beside results.csv gives it)"
             % (option, shown, "+".join(columns)))
    base = have.pop()
    if shown not in CONVERSIONS.get(base, {}):
        fail("%s %s: %s is in %s, which shows as %s" % (
            option, shown, "+".join(columns), base,
            ", ".join(CONVERSIONS.get(base, {base: 1}))))
    return CONVERSIONS[base][shown]


def axis_label(columns, units, shown, what=""):
    """The columns' names with their unit: `cache.psv.size_bytes (kB)`."""
    unit = shown or (units.get(columns[0]) if len({units.get(c) for c in columns}) == 1 else None)
    text = "+".join(columns) + what
    return "%s (%s)" % (text, unit) if unit else text


def read_rows(path, needed, where):
    columns, rows = read_table(path, set(needed + [w[0] for w in where] + ["status"]))
    for column in needed + [w[0] for w in where]:
        if column not in columns:
            fail("%s: no column %s (columns: %s)" % (path, column, ", ".join(columns)))
    rows = [r for r in rows if r.get("status", "done") == "done"]
    return [r for r in rows if all(r[c] == v for c, v in where)]


def series_points(rows, x, y_columns, by):
    """{series: [(x, mean of the y columns' sum over the point's frames)]}, x in first-seen
    order."""
    sums = {}
    for r in rows:
        value = 0.0
        for y in y_columns:
            term = number(r[y])
            if term is None:
                fail("%s: %r is not a finite number" % (y, r[y]))
            value += term
        key = (r[by], r[x])
        total, count = sums.get(key, (0.0, 0))
        sums[key] = (total + value, count + 1)
    series = {}
    for (name, xv), (total, count) in sums.items():
        series.setdefault(name, []).append((xv, total / count))
    return series


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", help="a sweep's results.csv")
    parser.add_argument("--x", required=True, help="the axis column")
    parser.add_argument("--y", required=True,
                        help="the metric column, or columns joined by + to plot their sum")
    parser.add_argument("--by", default="algorithm", help="one line per value of this column")
    parser.add_argument("--where", action="append", default=[],
                        help="keep rows with column=value (repeatable)")
    parser.add_argument("--logx", action="store_true")
    parser.add_argument("--logy", action="store_true")
    parser.add_argument("--title", default="")
    parser.add_argument("--ylabel", help="the y axis's label (default: the metric, its unit)")
    parser.add_argument("--x-unit", help="show the axis in this unit: kB, KiB, MB, MiB, GB "
                        "for bytes; us, ms, s for ns (the unit from columns.json)")
    parser.add_argument("--y-unit", help="show the metric in this unit, as --x-unit")
    parser.add_argument("--out", help="output path without extension "
                        "(default: <results dir>/<y>-vs-<x>)")
    parser.add_argument("--print", dest="print_table", action="store_true",
                        help="also print the plotted values")
    args = parser.parse_args()

    where = []
    for w in args.where:
        if "=" not in w:
            fail("--where %s: expected column=value" % w)
        where.append(tuple(w.split("=", 1)))
    y_columns = args.y.split("+")
    rows = read_rows(args.results, [args.x, args.by] + y_columns, where)
    if not rows:
        fail("%s: no finished rows to plot" % args.results)
    units = read_units(args.results)
    x_scale = scale_for("--x-unit", [args.x], units, args.x_unit)
    y_scale = scale_for("--y-unit", y_columns, units, args.y_unit)
    series = series_points(rows, args.x, y_columns, args.by)
    numeric = all(number(xv) is not None for points in series.values() for xv, _ in points)
    if x_scale != 1.0 and not numeric:
        fail("--x-unit %s: %s is not a number in every row" % (args.x_unit, args.x))

    reproducible_svg(plt)
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    order = []
    for points in series.values():
        for xv, _ in points:
            if xv not in order:
                order.append(xv)
    for name, points in series.items():
        if numeric:
            points = sorted(points, key=lambda p: float(p[0]))
            xs = [float(xv) * x_scale for xv, _ in points]
        else:
            xs = [order.index(xv) for xv, _ in points]
        ys = [yv * y_scale for _, yv in points]
        ax.plot(xs, ys, marker="o", label=name)
        if args.print_table:
            for xv, yv in points:
                print("%s,%s,%.17g" % (name, xv, yv * y_scale))
    if not numeric:
        ax.set_xticks(range(len(order)))
        ax.set_xticklabels(order)
    if args.logx:
        ax.set_xscale("log", base=2 if numeric else 10)
    if args.logy:
        ax.set_yscale("log")
    ax.set_xlabel(axis_label([args.x], units, args.x_unit))
    ax.set_ylabel(args.ylabel or axis_label(y_columns, units, args.y_unit, ", mean per frame"))
    if args.title:
        ax.set_title(args.title)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(title=args.by)
    fig.tight_layout()
    out = args.out or os.path.join(os.path.dirname(args.results) or ".",
                                   "%s-vs-%s" % (args.y.replace("+", "-plus-"), args.x))
    save_figure(fig, out)
    print(out + ".png", file=sys.stderr)


if __name__ == "__main__":
    main()
