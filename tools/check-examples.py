#!/usr/bin/env python3
"""Runs the programs of examples/ (built against an installed ogive by tools/check-install.sh) and
checks what they print against figures worked out without them.

usage: tools/check-examples.py BINDIR DATADIR [REFERENCE_DIR]
  BINDIR: where first-flight, firmware, controller and host-fly were built
  DATADIR: the installed <datadir>/ogive (motors/, designs/), given to host-fly as OGIVE_DATADIR
  REFERENCE_DIR: ../shared/reference, when present: host-fly is also held to OpenRocket's stored apogee
OGIVE_PROGRAM (environment): the installed `ogive`, which flies hil-board in the loop
"""
import os
import re
import subprocess
import sys

failures = []


def run(args, env=None):
    r = subprocess.run(args, capture_output=True, text=True, env=env, timeout=120)
    if r.returncode != 0:
        failures.append("%s exited %d: %s" % (" ".join(args), r.returncode, (r.stdout + r.stderr)[-500:]))
    return r.stdout + r.stderr


def figures(text):
    return {m.group(1): float(m.group(2)) for m in re.finditer(r"^(\w+) (-?[0-9.]+)", text, re.M)}


def check(what, ok, detail):
    print("%s %s: %s" % ("ok" if ok else "FAIL", what, detail))
    if not ok:
        failures.append(what)


def main(argv):
    if len(argv) < 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    bindir, datadir = argv[1], argv[2]
    reference = argv[3] if len(argv) > 3 else ""

    # first-flight: an 18 mm rocket of ~60 g on a C6 climbs some 300 m (OpenRocket's own example
    # design, which og_example_simple copies, shows 300-350 m on a C6-5)
    out = run([os.path.join(bindir, "first-flight")])
    m = re.search(r"apogee ([0-9.]+) m at ([0-9.]+) s", out)
    check("first-flight apogee", bool(m) and 250 < float(m.group(1)) < 400 and 5 < float(m.group(2)) < 10,
          out.strip())

    # firmware: the barometer's apogee is the simulator's within 2 m (the barometer's noise is 1.2 Pa,
    # 0.1 m, its resolution 0.1 m); the deployment comes after the true apogee, within 1 s (a 1 m drop
    # from rest takes 0.45 s, three 100 Hz samples 0.03 s more); under the parachute it lands at under
    # 6 m/s (a 30 cm canopy on 60 g: about 4; with no parachute it would fall at over 20)
    f = figures(run([os.path.join(bindir, "firmware")]))
    check("firmware deploys", f.get("deployed") == 1, "deployed %s" % f.get("deployed"))
    check("firmware barometric apogee", abs(f.get("baro_apogee", 0) - f.get("sim_apogee", 1e9)) < 2.0,
          "%s m against the simulator's %s m" % (f.get("baro_apogee"), f.get("sim_apogee")))
    delay = f.get("deploy_time", 0) - f.get("sim_apogee_time", 0)
    check("firmware deploys after apogee", 0 < delay < 1.0, "%.3f s after the simulator's apogee" % delay)
    check("firmware lands under its parachute", 0 < f.get("sim_ground_hit_velocity", 0) < 6.0,
          "%s m/s" % f.get("sim_ground_hit_velocity"))
    check("firmware sees the launch", 1.0 <= f.get("launch_detected", 0) < 1.2,
          "%s s (the pad time is 1 s)" % f.get("launch_detected"))

    # controller: it holds the rate it was given (a turn a second) within 3 % over its last second,
    # and the rate it reaches is its own doing (the design's fins have no cant: it would not roll)
    out = run([os.path.join(bindir, "controller")])
    f = figures(out)
    target = 2 * 3.141592653589793
    check("controller target", abs(f.get("target_rate", 0) - target) < 1e-3, "%s rad/s" % f.get("target_rate"))
    check("controller holds the rate", 0 <= f.get("mean_error_last_second", -1) < 0.03 * target,
          "mean |error| %s rad/s over the last second" % f.get("mean_error_last_second"))
    rates = [float(x) for t, x in re.findall(r"^t ([0-9.]+) roll_rate (-?[0-9.]+)", out, re.M) if float(t) < 1.5]
    check("controller: no roll before it acts", bool(rates) and max(abs(r) for r in rates) < 1e-6,
          "roll rates under thrust %s" % rates[:4])

    # host-fly: the installed design's first simulation, with the installed motors found by the
    # library itself; events in the order of a flight
    env = dict(os.environ, OGIVE_DATADIR=datadir, HOME="/nonexistent", OGIVE_MOTORS="")
    out = run([os.path.join(bindir, "host-fly")], env)
    events = re.findall(r"^event (\w+)", out, re.M)
    order = ["launch", "liftoff", "burnout", "apogee", "ground_hit"]
    seen = [e for e in events if e in order]
    # the parachute opens after the burnout and before the ground (its ejection delay may fire it a
    # little before the apogee: the design's A8-3 does, 0.04 s before)
    chute = [i for i, e in enumerate(events) if e == "recovery_deployment"]
    check("host-fly events", seen == order and len(chute) == 1 and
          events.index("burnout") < chute[0] < events.index("ground_hit"), " ".join(events))
    m = re.search(r"^motors (\d+)", out, re.M)
    check("host-fly finds the installed motors", bool(m) and int(m.group(1)) > 1000, m.group(0) if m else out[-300:])
    m = re.search(r"^apogee ([0-9.]+) m", out, re.M)
    ev = re.search(r"^event apogee +t +[0-9.]+ s +altitude +([0-9.]+) m", out, re.M)
    check("host-fly apogee event", bool(m and ev) and abs(float(m.group(1)) - float(ev.group(1))) < 0.5,
          "summary %s, event %s" % (m and m.group(1), ev and ev.group(1)))
    design = os.path.join(reference, "designs", "v1-simple-model-rocket.ork") if reference else ""
    if design and os.path.exists(design):
        out = run([os.path.join(bindir, "host-fly"), design, "4"], env)
        m = re.search(r"^apogee ([0-9.]+) m", out, re.M)
        o = re.search(r"^openrocket_apogee ([0-9.]+) m", out, re.M)
        # measured: 273.5 m against OpenRocket's 270.8 (1 %); held to 3 %
        check("host-fly against OpenRocket", bool(m and o) and abs(float(m.group(1)) / float(o.group(1)) - 1) < 0.03,
              "%s m, OpenRocket %s m" % (m and m.group(1), o and o.group(1)))
    else:
        print("skipped host-fly against OpenRocket: no ../shared/reference")

    # hil-board: flown by `ogive hil` on a pty in lock-step, the installed design's B6-4 with the board
    # deploying alone; ogive's own checks are the verdict: the deployment within 1 s of the true
    # apogee (as for firmware above) and not under thrust
    ogive = os.environ.get("OGIVE_PROGRAM", "")
    if ogive:
        out = run([ogive, "hil", os.path.join(datadir, "designs", "simple.ork"), "--sim", "2", "--board-deploys",
                   "--pty", "--exec", os.path.join(bindir, "hil-board") + " {}", "--drogue-device", "0", "--check-drogue", "1",
                   "--check-no-fire-under-thrust"], env)
        check("hil-board deploys at apogee", "checks: all hold" in out and re.search(r"^ +[0-9.]+ s +deploy 0 ", out, re.M),
              "; ".join(l.strip() for l in out.split("\n") if "board " in l or "ok:" in l or "FAIL" in l))
    else:
        print("skipped hil-board: no OGIVE_PROGRAM")

    if failures:
        print("check-examples: %d failed" % len(failures))
        return 1
    print("check-examples: every example ran as expected")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
