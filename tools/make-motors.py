#!/usr/bin/env python3
"""Writes motors/*.eng: the motors shipped with ogive, as RASP files.

These are NOT measured thrust curves. Each is an approximation built from a motor's published
summary figures (total impulse, peak thrust, burn time, propellant and total mass, diameter,
length, delays) by the shape model below, so that ogive can fly common motors on a fresh install.
For real work, download measured curves from thrustcurve.org into ~/.local/share/ogive/motors
(see docs/motors.md): a name lookup prefers them over these.

The figures are the manufacturers' and certification bodies' figures as commonly published (rounded,
recalled for this table; the certified measured impulses, not the catalogue's class maxima such as
"10.0 N s" for a C6, which sit on a class boundary); check them against the manufacturer's data
sheet before relying on them. Checked against the measured curves of thrustcurve.org (2015 set, the
project's reference data, which is not copied here): the Estes impulses agree within 6 %; AeroTech
F50T, I211W, J350W and the Hypertek J250 within 1 % of one of their measured curves; but the G40W
(120 against 99 N s), G80T (137 against 100) and H128W (219 against 156-178) figures are doubtful
and should be checked first. The published average thrust is listed for comparison only: the
curve's average thrust is total impulse / burn time, by construction.

Shape model, on u = t / burn time, with four shape parameters per motor:
  rise     0 <= u <= u_peak        cosine rise from 0 to the peak thrust P
  spike    u_peak <= u <= u_sus    cosine blend from P down to the sustain level S
  sustain  u_sus <= u <= u_tail    linear from S to k * S (k < 1 regressive, k > 1 progressive)
  tail     u_tail <= u <= 1        cosine tail-off from k * S to 0 at burnout
The curve is affine in S, so S is solved exactly so that the trapezoidal integral of the written
points (what every RASP reader computes) equals the total impulse; after rounding the points to
the printed digits S is corrected again, and the script checks the integral to 1e-5 relative, the
peak to 0.1 %, and 0 < S, k S <= P.

usage: tools/make-motors.py [OUTPUT_DIR]   (default: motors/ beside tools/)
Python 3 standard library only.
"""
import math
import os
import sys

# name, manufacturer, type, diameter mm, length mm, delays, total impulse N s, published average
# thrust N, peak thrust N, burn time s, propellant kg, total kg, (u_peak, u_sus, u_tail, k)
MOTORS = [
    # Estes black powder: a core-burning ignition spike, then an end-burning sustain
    ("A8", "Estes", "single-use", 18, 70, "3-5", 2.2, 3.0, 10.7, 0.73, 0.00312, 0.0162, (0.18, 0.30, 0.90, 0.95)),
    ("B4", "Estes", "single-use", 18, 70, "2-4", 4.3, 4.0, 13.3, 1.10, 0.00833, 0.0199, (0.12, 0.24, 0.93, 1.00)),
    ("B6", "Estes", "single-use", 18, 70, "0-2-4-6", 4.3, 5.4, 12.1, 0.83, 0.00624, 0.0191, (0.22, 0.38, 0.90, 1.00)),
    ("C6", "Estes", "single-use", 18, 70, "0-3-5-7", 8.8, 4.7, 14.1, 1.86, 0.0125, 0.0241, (0.11, 0.22, 0.93, 1.00)),
    ("C11", "Estes", "single-use", 24, 70, "0-3-5-7", 8.8, 10.8, 21.6, 0.88, 0.0110, 0.0330, (0.25, 0.40, 0.88, 0.95)),
    ("D12", "Estes", "single-use", 24, 70, "0-3-5-7", 16.8, 10.1, 29.7, 1.65, 0.0249, 0.0440, (0.15, 0.30, 0.92, 1.00)),
    ("E12", "Estes", "single-use", 24, 95, "0-4-6-8", 28.5, 11.7, 32.9, 2.44, 0.0358, 0.0585, (0.10, 0.20, 0.94, 1.00)),
    # AeroTech composites: White Lightning (W) slightly regressive, Blue Thunder (T) a sharper start
    ("F50T", "AeroTech", "single-use", 29, 98, "4-6-9", 77.0, 50.0, 87.0, 1.55, 0.0379, 0.0849, (0.04, 0.15, 0.85, 0.75)),
    ("G40W", "AeroTech", "single-use", 29, 124, "4-7-10", 120.0, 40.0, 70.0, 3.00, 0.0620, 0.1260, (0.05, 0.25, 0.80, 0.60)),
    ("G80T", "AeroTech", "single-use", 29, 124, "4-7-10-14", 137.0, 80.0, 110.0, 1.70, 0.0625, 0.1080, (0.04, 0.15, 0.85, 0.75)),
    ("H128W", "AeroTech", "reload", 29, 194, "6-10-14", 219.0, 128.0, 176.0, 1.70, 0.0940, 0.2060, (0.06, 0.20, 0.85, 0.80)),
    ("I211W", "AeroTech", "reload", 38, 248, "6-10-14", 431.0, 211.0, 290.0, 2.04, 0.2320, 0.4180, (0.06, 0.20, 0.85, 0.80)),
    ("J350W", "AeroTech", "reload", 38, 337, "6-10-14", 700.0, 350.0, 460.0, 2.00, 0.3700, 0.6560, (0.06, 0.20, 0.85, 0.80)),
    # a nitrous-oxide hybrid: quick start, regressive as the tank pressure falls
    ("J250", "Hypertek", "hybrid", 54, 710, "P", 725.0, 250.0, 320.0, 2.90, 0.4350, 1.9000, (0.04, 0.12, 0.88, 0.90)),
]

SOURCE = {
    "Estes": "Estes / NAR certification figures",
    "AeroTech": "AeroTech / certification figures",
    "Hypertek": "Hypertek / certification figures",
}


def shape(u, peak, level, p):
    """Thrust at u = t / burn time for sustain level `level` (affine in `level`)."""
    u_peak, u_sus, u_tail, k = p
    if u <= u_peak:
        return peak * (1 - math.cos(math.pi * u / u_peak)) / 2
    if u <= u_sus:
        c = (1 + math.cos(math.pi * (u - u_peak) / (u_sus - u_peak))) / 2
        return level + (peak - level) * c
    if u <= u_tail:
        return level * (1 + (k - 1) * (u - u_sus) / (u_tail - u_sus))
    return level * k * (1 + math.cos(math.pi * (u - u_tail) / (1 - u_tail))) / 2


def grid(p):
    """Sample points in u: dense where the thrust bends (rise, spike, tail)."""
    u_peak, u_sus, u_tail, _ = p
    us = []
    us += [u_peak * i / 6 for i in range(1, 7)]
    us += [u_peak + (u_sus - u_peak) * i / 6 for i in range(1, 7)]
    us += [u_sus + (u_tail - u_sus) * i / 4 for i in range(1, 5)]
    us += [u_tail + (1 - u_tail) * i / 8 for i in range(1, 9)]
    return us


def trapezoid(points):
    area = 0.0
    last_t, last_f = 0.0, 0.0  # RASP readers add (0, 0)
    for t, f in points:
        area += (t - last_t) * (f + last_f) / 2
        last_t, last_f = t, f
    return area


def build(row):
    name, maker, kind, dia, length, delays, impulse, avg_pub, peak, burn, prop, total, p = row
    us = grid(p)

    def points(level, digits=None):
        pts = []
        for u in us:
            t, f = u * burn, shape(u, peak, level, p)
            if digits:
                t, f = round(t, 5), round(f, 5)
            pts.append((t, f))
        pts[-1] = (pts[-1][0], 0.0)
        return pts

    i0 = trapezoid(points(0.0))
    i1 = trapezoid(points(1.0))
    level = (impulse - i0) / (i1 - i0)
    for _ in range(6):  # rounding to the printed digits moves the integral a little: correct S
        written = points(level, True)
        level += (impulse - trapezoid(written)) / (i1 - i0)
    written = points(level, True)
    got = trapezoid(written)
    k = p[3]
    if not (0 < level <= peak and 0 < k * level <= peak):
        raise SystemExit("%s %s: sustain level %.3f N does not fit under the peak %.1f N" % (maker, name, level, peak))
    if abs(got - impulse) > 1e-5 * impulse:
        raise SystemExit("%s %s: integral %.6f N s, wanted %.6f" % (maker, name, got, impulse))
    top = max(f for _, f in written)
    if abs(top - peak) > 1e-3 * peak:
        raise SystemExit("%s %s: peak %.3f N, wanted %.3f" % (maker, name, top, peak))
    if prop > total:
        raise SystemExit("%s %s: propellant heavier than the motor" % (maker, name))
    return written, level, got


def write(row, out_dir):
    name, maker, kind, dia, length, delays, impulse, avg_pub, peak, burn, prop, total, p = row
    written, level, got = build(row)
    u_peak, u_sus, u_tail, k = p
    lines = [
        "; %s %s - an approximation built from the published figures, not a measured curve." % (maker, name),
        "; Published figures (%s, rounded): total impulse %g N s, average thrust %g N," % (SOURCE[maker], impulse, avg_pub),
        ";   peak thrust %g N, burn time %g s, propellant %g g, total %g g, %g x %g mm, delays %s."
        % (peak, burn, prop * 1000, total * 1000, dia, length, delays),
        "; Shape model (tools/make-motors.py): cosine rise to the peak at %d %% of the burn, decay to the" % round(u_peak * 100),
        ";   sustain by %d %%, sustain %s to %d %% of its level at %d %%, cosine tail-off to zero at burnout."
        % (round(u_sus * 100), "level" if k == 1 else ("regressive" if k < 1 else "progressive"), round(k * 100),
           round(u_tail * 100)),
        "; The sustain level (%.3f N) is solved so that the trapezoidal integral of the points is the total" % level,
        ";   impulse (%.4f N s here); average thrust = impulse / burn time = %.2f N." % (got, impulse / burn),
        "; For measured curves download the motor from thrustcurve.org into ~/.local/share/ogive/motors.",
        "; Generated by tools/make-motors.py: edit the table there, not this file.",
        "; type: %s" % kind,
        "%s %g %g %s %.5f %.5f %s" % (name, dia, length, delays, prop, total, maker),
    ]
    for t, f in written:
        lines.append("   %.5f %.5f" % (t, f))
    path = os.path.join(out_dir, "%s_%s.eng" % (maker, name))
    with open(path, "w", newline="\n") as fh:
        fh.write("\n".join(lines) + "\n")
    return path


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "motors")
    os.makedirs(out_dir, exist_ok=True)
    for row in MOTORS:
        print(write(row, out_dir))


if __name__ == "__main__":
    main()
