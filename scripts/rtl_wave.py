#!/usr/bin/python3
"""Draws a window of a VCD as a timing diagram (PNG or SVG), for docs/rtl.md's pictures of one
transaction on an RTL block's pins.

  scripts/rtl_wave.py WAVES.vcd --trigger h.psv_pool.rtl.lock_valid \\
      --signals h.psv_pool.rtl.clk,h.psv_pool.rtl.lock_valid,... --before 4 --after 8 -o out.png

Signals are named by their scope path below the VCD's top (a suffix is enough); the window
opens `--before` nanoseconds before the trigger's first rise (its first change to nonzero;
`--rise N` takes the Nth) and closes `--after` nanoseconds after it; times are drawn from
that rise. Buses show their
values in hexadecimal. Exit 2 with a message on a bad file or name.
"""

import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def fail(message):
    print(f"rtl_wave.py: {message}", file=sys.stderr)
    sys.exit(2)


def parse_vcd(path):
    """Returns (timescale in ns, {name: width}, {name: [(time, value)]})."""
    try:
        text = open(path, encoding="utf-8").read()
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    tokens = text.split()
    scale_ns = 1e-3  # ps, hsvsim's unit
    scopes, names, widths = [], {}, {}
    i = 0
    while i < len(tokens):
        t = tokens[i]
        if t == "$timescale":
            unit = tokens[i + 1]
            factors = {"fs": 1e-6, "ps": 1e-3, "ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
            digits = "".join(ch for ch in unit if ch.isdigit()) or "1"
            scale_ns = int(digits) * factors.get(unit.lstrip("0123456789"), 1e-3)
        elif t == "$scope":
            scopes.append(tokens[i + 2])
        elif t == "$upscope":
            scopes.pop()
        elif t == "$var":
            width, ident, name = int(tokens[i + 2]), tokens[i + 3], tokens[i + 4]
            full = ".".join(scopes[1:] + [name])
            names.setdefault(ident, []).append(full)
            widths[full] = width
        elif t == "$enddefinitions":
            i += 1
            break
        i += 1
    changes = {n: [] for n in widths}
    time = 0
    while i < len(tokens):
        t = tokens[i]
        if t.startswith("#"):
            time = int(t[1:])
        elif t[0] in "bBrR":
            value, ident = t[1:], tokens[i + 1]
            i += 1
            for n in names.get(ident, []):
                changes[n].append((time * scale_ns, int(value, 2) if set(value) <= {"0", "1"} else 0))
        elif t[0] in "01xXzZ" and len(t) > 1:
            for n in names.get(t[1:], []):
                changes[n].append((time * scale_ns, 1 if t[0] == "1" else 0))
        i += 1
    return widths, changes


def resolve(name, widths):
    matches = [n for n in widths if n == name or n.endswith("." + name)]
    if not matches:
        fail(f"no signal named {name}")
    return min(matches, key=len)


def value_at(changes, t):
    v = 0
    for time, value in changes:
        if time > t:
            break
        v = value
    return v


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("vcd")
    parser.add_argument("--trigger", required=True)
    parser.add_argument("--signals", required=True, help="comma-separated")
    parser.add_argument("--before", type=float, default=4.0, help="ns before the trigger")
    parser.add_argument("--after", type=float, default=10.0, help="ns after the trigger")
    parser.add_argument("--rise", type=int, default=1, help="the trigger's Nth rise, from 1")
    parser.add_argument("--title", default="")
    parser.add_argument("-o", "--output", required=True)
    args = parser.parse_args()

    widths, changes = parse_vcd(args.vcd)
    trigger = resolve(args.trigger, widths)
    rises = [t for t, v in changes[trigger] if v]
    if args.rise < 1 or args.rise > len(rises):
        fail(f"{trigger} changes to nonzero {len(rises)} times, not {args.rise}")
    origin = rises[args.rise - 1]
    t0, t1 = origin - args.before, origin + args.after
    signals = [resolve(s, widths) for s in args.signals.split(",")]

    fig, ax = plt.subplots(figsize=(9, 0.45 * len(signals) + 0.8))
    for row, name in enumerate(signals):
        y = len(signals) - 1 - row
        points = [(t0, value_at(changes[name], t0))]
        points += [(t, v) for t, v in changes[name] if t0 < t < t1]
        points.append((t1, points[-1][1]))
        if widths[name] == 1:
            xs, ys = [], []
            for (ta, va), (tb, _) in zip(points, points[1:]):
                xs += [ta, tb]
                ys += [y + 0.1 + 0.6 * va] * 2
            ax.plot([x - origin for x in xs], ys, color="tab:blue", linewidth=1.2)
        else:
            for (ta, va), (tb, _) in zip(points, points[1:]):
                xa, xb = ta - origin, tb - origin
                ax.fill_between([xa, xb], y + 0.1, y + 0.7, color="tab:green", alpha=0.15)
                ax.plot([xa, xb, xb, xa, xa], [y + 0.1, y + 0.1, y + 0.7, y + 0.7, y + 0.1],
                        color="tab:green", linewidth=0.8)
                if tb - ta > (t1 - t0) / 40:
                    ax.text((xa + xb) / 2, y + 0.4, f"{va:x}", ha="center", va="center",
                            fontsize=7)
        ax.text(-args.before - (t1 - t0) * 0.01, y + 0.4, name.split(".")[-1], ha="right",
                va="center", fontsize=8)
    ax.set_xlim(-args.before, args.after)
    ax.set_ylim(-0.2, len(signals))
    ax.set_yticks([])
    ordinal = "first" if args.rise == 1 else f"rise {args.rise}"
    ax.set_xlabel(f"ns from {trigger.split('.')[-1]}'s {ordinal}, at {origin / 1e3:.3f} us")
    if args.title:
        ax.set_title(args.title, fontsize=9)
    ax.grid(axis="x", linestyle=":", linewidth=0.5)
    fig.tight_layout()
    try:
        fig.savefig(args.output, dpi=120)
    except OSError as e:
        fail(f"{args.output}: {e.strerror}")


if __name__ == "__main__":
    main()
