#!/usr/bin/env python3
"""Writes tests/gestures/data/hand_strokes.txt: gesture strokes as a hand draws them (issue 22).

Independent of the recognizers and of tests/gestures/stroke_generator.hpp: every stroke is a
fresh ideal shape with its own random proportions (uneven arms, short or long barbs, closed,
retraced or single-barbed arrow heads, loops of any size and aspect), then moved as a hand
moves a pen:
  - corners rounded by the hand's limited bandwidth (a Gaussian along the path),
  - speed by the two-thirds power law (v ∝ κ^(-1/3): slow at corners, a stop at each cusp) with
    a bell at the start and end and slow speed changes in between,
  - low-frequency wobble (a few sines over the stroke's duration) and a little tremor,
  - pen-down/pen-up hooks, sampled at a device rate (60-160 Hz) with noise, often on integer
    pixels (a mouse).
Near misses are drawn the same way as the gestures: checkmarks, L shapes, circles, zigzags,
lines, arcs, waves. Each stroke goes to the "tune" or the "held-out" half, alternately within
its variant; the recognizers may be developed against "tune" only.

Run once; the file is data (regenerate only on purpose: python3 scripts/make-hand-strokes.py).
Format, one stroke a line: CLASS SPLIT VARIANT N x1 y1 ... xN yN  (pixels, y down).
"""
import argparse
import math
import os
import random

# The classes the kernel names, and how many strokes per variant and half.
VARIANTS = {
    "pigtail": [("loop", 30), ("elliptic-loop", 25), ("tilted-loop", 25)],
    "drill-down": [("v", 40), ("uneven-arms", 40)],
    "roll-up": [("caret", 40), ("uneven-arms", 40)],
    "arrow": [("retraced-head", 40), ("closed-head", 40), ("single-barb", 40), ("short-barbs", 40)],
    "none": [("line", 40), ("arc", 40), ("circle", 40), ("zigzag", 40), ("checkmark", 40), ("l-shape", 40),
             ("wave", 40)],
}


def polar(angle, length):
    return (length * math.cos(angle), length * math.sin(angle))


def add(a, b):
    return (a[0] + b[0], a[1] + b[1])


# Ideal shapes, y down, in units where the shape's main length is about 1. Each returns corner
# points (a polyline) that the hand then follows.

def pigtail(rng, variant):
    """A line with a loop in it: the pen goes along, turns a loop that crosses its own path, goes on."""
    before, after = rng.uniform(0.3, 0.6), rng.uniform(0.3, 0.6)
    radius = rng.uniform(0.07, 0.16)
    advance = radius * rng.uniform(0.15, 0.6)  # a prolate trochoid: a loop when advance < radius
    aspect = rng.uniform(0.55, 1.6) if variant == "elliptic-loop" else 1.0
    tilt = rng.uniform(-0.6, 0.6) if variant == "tilted-loop" else 0.0
    pts = [(0.0, 0.0), (before, 0.0)]
    loop = []
    for k in range(1, 61):
        th = 2 * math.pi * k / 60
        loop.append((advance * th + radius * math.sin(th), -aspect * radius * (1 - math.cos(th))))
    c, s = math.cos(tilt), math.sin(tilt)
    pts += [(before + c * x - s * y, c * y + s * x) for x, y in loop]
    end = pts[-1]
    pts.append((end[0] + after, end[1]))
    return pts


def chevron(rng, variant, tip_down):
    """V (tip down) or Λ (tip up): two straight arms at an opening of 25-80°, arm ratio ≥ 0.6."""
    half = math.radians(rng.uniform(12.5, 40))
    first = 1.0
    second = rng.uniform(0.6, 1.0) if variant == "uneven-arms" else rng.uniform(0.85, 1.0)
    if rng.random() < 0.5:
        first, second = second, first
    up = -1 if tip_down else 1  # y of the arms' ends relative to the tip (y down)
    start = (-first * math.sin(half), up * first * math.cos(half))
    end = (second * math.sin(half), up * second * math.cos(half))
    return [start, (0.0, 0.0), end]


def arrow(rng, variant):
    """A shaft along +x to the tip at (1, 0), then a head drawn back from the tip."""
    short = variant == "short-barbs"
    barb = lambda: rng.uniform(0.10, 0.13) if short else rng.uniform(0.12, 0.35)
    angle = lambda: math.radians(rng.uniform(20, 50))
    tip = (1.0, 0.0)
    left = add(tip, polar(math.pi - angle(), barb()))
    right = add(tip, polar(math.pi + angle(), barb()))
    head = variant
    if short:
        head = rng.choice(["retraced-head", "closed-head"])
    if head == "retraced-head":
        return [(0.0, 0.0), tip, left, tip, right]
    if head == "closed-head":
        over = rng.uniform(0.0, 0.04)  # the pen runs on a little past where it closed the head
        back = add(tip, polar(math.pi + rng.uniform(-0.5, 0.5), over)) if over > 0.01 else tip
        return [(0.0, 0.0), tip, left, right, back]
    return [(0.0, 0.0), tip, left]  # single barb


def negative(rng, variant):
    if variant == "line":
        return [(0.0, 0.0), (1.0, 0.0)]
    if variant == "arc":
        sag = rng.uniform(0.05, 0.15)
        return [(t, 4 * sag * t * (1 - t)) for t in (k / 30 for k in range(31))]
    if variant == "circle":
        turns = rng.uniform(0.95, 1.12)
        aspect = rng.uniform(0.7, 1.3)
        return [(0.5 * math.cos(2 * math.pi * turns * k / 80), 0.5 * aspect * math.sin(2 * math.pi * turns * k / 80))
                for k in range(81)]
    if variant == "zigzag":
        segments = rng.randint(3, 6)
        width, height = rng.uniform(0.1, 0.3), rng.uniform(0.15, 0.4)
        return [(k * width, height * (k % 2)) for k in range(segments + 1)]
    if variant == "checkmark":
        # ✓: a short stroke down to the vertex, then a long one up; 60-100° between them.
        long_arm = 1.0
        short_arm = rng.uniform(0.25, 0.45)
        long_dir = math.radians(rng.uniform(20, 45))  # the long arm from vertical, leaning right
        between = math.radians(rng.uniform(60, 100))
        vertex = (0.0, 0.0)
        end = (long_arm * math.sin(long_dir), -long_arm * math.cos(long_dir))
        start_dir = long_dir - between
        start = (short_arm * math.sin(start_dir), -short_arm * math.cos(start_dir))
        return [start, vertex, end]
    if variant == "l-shape":
        corner = math.radians(rng.uniform(80, 100))
        down, across = 1.0, rng.uniform(0.5, 1.0)
        return [(0.0, -down), (0.0, 0.0), (across * math.sin(corner), -across * math.cos(corner))]
    if variant == "wave":
        periods, amp = rng.uniform(1, 3), rng.uniform(0.05, 0.2)
        return [(t, amp * math.sin(2 * math.pi * periods * t)) for t in (k / 60 for k in range(61))]
    raise ValueError(variant)


def ideal(rng, cls, variant):
    """The shape and how it may be oriented: (points, rotation in radians)."""
    if cls == "pigtail":
        return pigtail(rng, variant), rng.uniform(0, 2 * math.pi)
    if cls in ("drill-down", "roll-up"):
        return chevron(rng, variant, cls == "drill-down"), math.radians(rng.uniform(-20, 20))
    if cls == "arrow":
        return arrow(rng, variant), rng.uniform(0, 2 * math.pi)
    pts = negative(rng, variant)
    if variant == "checkmark":
        return pts, math.radians(rng.uniform(-20, 20))
    if variant == "l-shape":  # an L, Γ, ⅃ or 7: near one of the four axis-aligned orientations
        return pts, rng.choice([0, 0.5, 1, 1.5]) * math.pi + math.radians(rng.uniform(-12, 12))
    return pts, rng.uniform(0, 2 * math.pi)


# The hand.

def densify(pts, step):
    out = [pts[0]]
    for a, b in zip(pts, pts[1:]):
        d = math.dist(a, b)
        n = max(1, int(math.ceil(d / step)))
        out += [(a[0] + (b[0] - a[0]) * k / n, a[1] + (b[1] - a[1]) * k / n) for k in range(1, n + 1)]
    return out


def smooth(pts, sigma):
    """Gaussian along the (evenly spaced) path, ends held: corners come out round."""
    if sigma < 0.5:
        return pts
    r = int(3 * sigma)
    w = [math.exp(-0.5 * (k / sigma) ** 2) for k in range(-r, r + 1)]
    n = len(pts)
    out = []
    for i in range(n):
        sx = sy = sw = 0.0
        for k in range(-r, r + 1):
            j = min(max(i + k, 0), n - 1)
            sx += w[k + r] * pts[j][0]
            sy += w[k + r] * pts[j][1]
            sw += w[k + r]
        out.append((sx / sw, sy / sw))
    return out


def turning(pts, i, reach):
    """Curvature at point i from the turn between the chords `reach` points before and after."""
    a, b, c = pts[max(i - reach, 0)], pts[i], pts[min(i + reach, len(pts) - 1)]
    d1, d2 = math.dist(a, b), math.dist(b, c)
    if d1 == 0 or d2 == 0:
        return 0.0
    cross = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0])
    dot = (b[0] - a[0]) * (c[0] - b[0]) + (b[1] - a[1]) * (c[1] - b[1])
    return abs(math.atan2(cross, dot)) / (0.5 * (d1 + d2))


def hand(rng, corners, size, rotation, mirror, centre):
    step = 0.5  # pixels between the dense path's points
    c, s = math.cos(rotation), math.sin(rotation)
    placed = [((-x if mirror else x) * size, y * size) for x, y in corners]
    placed = [(centre[0] + c * x - s * y, centre[1] + s * x + c * y) for x, y in placed]
    # Hooks where the pen lands and lifts: a short flick in a random direction.
    if rng.random() < 0.3:
        placed.insert(0, add(placed[0], polar(rng.uniform(0, 2 * math.pi), size * rng.uniform(0.01, 0.03))))
    if rng.random() < 0.3:
        placed.append(add(placed[-1], polar(rng.uniform(0, 2 * math.pi), size * rng.uniform(0.01, 0.03))))
    path = smooth(densify(placed, step), size * rng.uniform(0.004, 0.02) / step)
    # Speed: the two-thirds power law, a bell over the stroke, slow changes of pace.
    n = len(path)
    length = sum(math.dist(a, b) for a, b in zip(path, path[1:]))
    pace = [(rng.uniform(0.1, 0.35), rng.uniform(0.5, 2.5), rng.uniform(0, 2 * math.pi)) for _ in range(2)]
    times = [0.0]
    s_along = 0.0
    for i in range(1, n):
        ds = math.dist(path[i - 1], path[i])
        s_along += ds
        u = s_along / max(length, 1e-9)
        kappa = max(turning(path, i, 4), 2.0 / size)
        v = kappa ** (-1.0 / 3.0)
        v *= max(0.15, math.sin(math.pi * u)) ** 0.6
        v *= 1 + sum(a * math.sin(2 * math.pi * f * u + ph) for a, f, ph in pace)
        times.append(times[-1] + ds / max(v, 1e-6))
    duration = rng.uniform(0.35, 1.4)
    scale = duration / times[-1]
    times = [t * scale for t in times]
    rate = rng.choice([60, 75, 90, 120, 125, 144, 160])
    wobble = [(size * rng.uniform(0.002, 0.008), rng.uniform(0.4, 2.5), rng.uniform(0, 2 * math.pi), rng.uniform(0, 2 * math.pi))
              for _ in range(3)]
    tremor = (rng.uniform(0.05, 0.3), rng.uniform(8, 12))
    noise = rng.uniform(0.0, 0.4)
    integer = rng.random() < 0.5
    out = []
    j = 0
    t = 0.0
    while True:
        while j + 1 < n and times[j + 1] < t:
            j += 1
        if j + 1 >= n:
            x, y = path[-1]
        else:
            f = (t - times[j]) / max(times[j + 1] - times[j], 1e-12)
            x = path[j][0] + f * (path[j + 1][0] - path[j][0])
            y = path[j][1] + f * (path[j + 1][1] - path[j][1])
        u = t / duration
        for a, f, px, py in wobble:
            x += a * math.sin(2 * math.pi * f * u + px)
            y += a * math.sin(2 * math.pi * f * u + py)
        x += tremor[0] * math.sin(2 * math.pi * tremor[1] * t)
        y += tremor[0] * math.cos(2 * math.pi * tremor[1] * t * 1.13)
        x += rng.gauss(0, noise)
        y += rng.gauss(0, noise)
        out.append((round(x), round(y)) if integer else (round(x, 1), round(y, 1)))
        if t >= duration:
            break
        t = min(duration, t + 1.0 / rate)
    return out


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--seed", type=int, default=22)
    parser.add_argument("-o", default=os.path.join(os.path.dirname(__file__), "..", "tests", "gestures", "data",
                                                   "hand_strokes.txt"))
    args = parser.parse_args()
    rng = random.Random(args.seed)
    lines = ["# Gesture strokes as a hand draws them: scripts/make-hand-strokes.py --seed %d (do not edit)." % args.seed,
             "# CLASS SPLIT VARIANT N x1 y1 ... xN yN   (pixels, y down; SPLIT: tune | held-out)"]
    for cls, variants in VARIANTS.items():
        for variant, per_half in variants:
            for k in range(2 * per_half):
                split = "tune" if k % 2 == 0 else "held-out"
                corners, rotation = ideal(rng, cls, variant)
                size = rng.uniform(60, 320)
                stroke = hand(rng, corners, size, rotation, rng.random() < 0.5, (rng.uniform(300, 500), rng.uniform(250, 350)))
                fmt = lambda v: ("%d" % v) if float(v).is_integer() else ("%.1f" % v)
                coords = " ".join(fmt(x) + " " + fmt(y) for x, y in stroke)
                lines.append("%s %s %s %d %s" % (cls, split, variant, len(stroke), coords))
    os.makedirs(os.path.dirname(args.o), exist_ok=True)
    with open(args.o, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
