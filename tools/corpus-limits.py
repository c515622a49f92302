#!/usr/bin/env python3
"""What the compile-time limits of include/ogive/config.h must hold for a corpus of real designs.

    tools/corpus-limits.py [--table] [DIR_OR_FILE ...]
    tools/corpus-limits.py --text FILE.ork      the strings the design's text pool holds, one a line
    tools/corpus-limits.py --check PRINT_LIMITS [DIR_OR_FILE ...]
        fails (exit 1) unless the limits a build has (PRINT_LIMITS, tests/print-limits.c, prints them)
        are at least four times the corpus maxima; OG_MAX_NAME and OG_MAX_MOTOR_DELAYS, which bound
        what motor files hold rather than designs, at least the maxima

With no argument it reads ../shared/reference/designs, ../shared/reference/wild (every .ork: plain XML,
gzip, or a ZIP holding rocket.ork) and the motor files of ../shared/reference/motors/* (.eng, .rse).
For each limit it prints the largest value any design (or motor file) needs and the file that needs
it. --table prints the same as a Markdown table. Exit status 0; 77 when ../shared is absent and no
path is given.

What is counted, as src/io/ork-read.c and src/core/pool.c store a design:
  - OG_MAX_COMPONENTS: the rocket, its stages and every component element under them, the pods
    (<podset>) and boosters (<parallelstage>, <boosterset>) and their contents included; "without
    pods and boosters" leaves them out;
  - OG_MAX_FIN_POINTS: the <point>s of one <freeformfinset>; OG_MAX_FIN_POINTS_TOTAL: those of all of
    them in the design;
  - OG_MAX_TEXT: og_rocket.text as the loader fills it: the NUL at offset 0, then each distinct
    non-empty string once with its NUL, those in pool.c's built-in table taking nothing: the design's
    name, the components' names and material names (a parachute's line material too), each motor
    configuration's id and name, each configured motor's manufacturer, designation and digest;
  - OG_MAX_STAGES: the <stage>s (serial stages) and the boosters: ogive numbers a parallel stage as
    a stage (og_rocket_stages); the serial stages alone are printed beside them;
  - OG_MAX_CONFIGS: <motorconfiguration>s with a configid; OG_MAX_MOUNTS: components with a
    <motormount>; OG_MAX_RECOVERY: parachutes and streamers;
  - OG_MAX_AERO_BODIES: nose cones, transitions and body tubes; OG_MAX_AERO_FINS: fin and tube-fin
    sets; OG_MAX_AERO_PROTRUSIONS: launch lugs and rail buttons; OG_MAX_AERO_TABLES: nose cones and
    transitions (a transition takes a table only when it widens aftwards, so this is an upper bound);
  - OG_MAX_CONFIG_EVENTS: the deployment and separation settings of one configuration
    (<deploymentconfiguration>, <separationconfiguration> naming its configid);
  - OG_MAX_WIND_LEVELS: the <windlevel>s of one simulation's multi-level wind;
  - OG_MAX_CURVE_POINTS: the points of one motor's thrust curve, plus the (0, 0) point
    og_motor_finish inserts when the curve does not start at 0 s; OG_MAX_MOTOR_DELAYS: the delays a
    motor lists; OG_MAX_NAME: a motor's manufacturer or designation (delay stripped) with its NUL."""
import gzip
import io
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED = os.path.join(os.path.dirname(ROOT), "shared", "reference")

KINDS = {"stage", "nosecone", "transition", "bodytube", "trapezoidfinset", "ellipticalfinset", "freeformfinset",
         "tubefinset", "launchlug", "railbutton", "innertube", "tubecoupler", "centeringring", "bulkhead",
         "engineblock", "masscomponent", "shockcord", "parachute", "streamer"}
PODS = {"podset", "parallelstage", "boosterset"}
BODIES = {"nosecone", "transition", "bodytube"}
FINS = {"trapezoidfinset", "ellipticalfinset", "freeformfinset", "tubefinset"}
PROTRUSIONS = {"launchlug", "railbutton"}


def builtin_strings():
    """The built-in strings of src/core/pool.c (the table `builtin[]`), which take no room in a design."""
    with open(os.path.join(ROOT, "src", "core", "pool.c"), encoding="utf-8") as f:
        src = f.read()
    body = src[src.index("builtin[] = {"):]
    body = body[:body.index("};")]
    body = re.sub(r"/\*.*?\*/", "", body, flags=re.S)
    return set(re.findall(r'"((?:[^"\\]|\\.)*)"', body))


def ork_bytes(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:2] == b"\x1f\x8b":
        return gzip.decompress(data)
    if data[:2] == b"PK":
        z = zipfile.ZipFile(io.BytesIO(data))
        names = z.namelist()
        inner = [n for n in names if n == "rocket.ork"] or [n for n in names if n.endswith(".ork")]
        return z.read(inner[0])
    return data


def text_of(e):
    """The element's text as the loader reads it (its own text nodes, trimmed of blanks), UTF-8 bytes."""
    own = (e.text or "") + "".join(c.tail or "" for c in e)
    return own.strip(" \t\n\r").encode("utf-8")


def measure_design(path, builtin):
    root = ET.fromstring(ork_bytes(path))
    rocket = root.find("rocket")
    need = {}
    strings = set()

    def intern(b):
        if b and b.decode("utf-8") not in builtin:
            strings.add(b)

    name = rocket.find("name")
    if name is not None:
        intern(text_of(name))
    configs = []
    for mc in rocket.findall("motorconfiguration"):
        cid = mc.get("configid")
        if cid is None or cid in configs:
            continue
        configs.append(cid)
        intern(cid.encode("utf-8"))
        nm = mc.find("name")
        if nm is not None:
            intern(text_of(nm))
    counts = {k: 0 for k in ("all", "today", "stages", "boosters", "mounts", "recovery", "bodies", "fins",
                             "protrusions", "tables", "fin_total")}
    counts["all"] = counts["today"] = 1  # the rocket
    fin_max = 0
    events = {c: 0 for c in configs}

    def walk(el, in_pod):
        nonlocal fin_max
        subs = el.find("subcomponents")
        if subs is None:
            return
        for c in subs:
            tag = c.tag
            if tag not in KINDS and tag not in PODS:
                continue
            pod = in_pod or tag in PODS
            counts["all"] += 1
            if not pod:
                counts["today"] += 1
            if tag == "stage":
                counts["stages"] += 1
            if tag in ("parallelstage", "boosterset"):
                counts["boosters"] += 1
            if tag in BODIES:
                counts["bodies"] += 1
            if tag in ("nosecone", "transition"):
                counts["tables"] += 1
            if tag in FINS:
                counts["fins"] += 1
            if tag in PROTRUSIONS:
                counts["protrusions"] += 1
            if tag in ("parachute", "streamer"):
                counts["recovery"] += 1
            n = c.find("name")
            if n is not None:
                intern(text_of(n))
            m = c.find("material")
            if m is not None:
                intern(text_of(m))
            if tag == "parachute":
                lm = c.find("linematerial")
                if lm is not None:
                    intern(text_of(lm))
            if tag == "freeformfinset":
                fp = c.find("finpoints")
                pts = len(fp.findall("point")) if fp is not None else 0
                fin_max = max(fin_max, pts)
                counts["fin_total"] += pts
            if c.find("motormount") is not None and tag in ("bodytube", "innertube"):
                counts["mounts"] += 1
                for mo in c.find("motormount").findall("motor"):
                    if mo.get("configid") not in events:
                        continue
                    for field in ("manufacturer", "designation", "digest"):
                        f = mo.find(field)
                        if f is not None:
                            intern(text_of(f))
            for ev in list(c.findall("deploymentconfiguration")) + list(c.findall("separationconfiguration")):
                if ev.get("configid") in events:
                    events[ev.get("configid")] += 1
            walk(c, pod)

    walk(rocket, False)
    wind = 0
    sims = root.find("simulations")
    if sims is not None:
        for s in sims.findall("simulation"):
            for w in s.findall("conditions/wind"):
                if w.get("model") == "multilevel":
                    wind = max(wind, len(w.findall("windlevel")))
    need["OG_MAX_COMPONENTS"] = counts["all"]
    need["components without pods and boosters"] = counts["today"]
    need["OG_MAX_FIN_POINTS"] = fin_max
    need["OG_MAX_FIN_POINTS_TOTAL"] = counts["fin_total"]
    need["OG_MAX_TEXT"] = 1 + sum(len(s) + 1 for s in strings)
    need["OG_MAX_STAGES"] = counts["stages"] + counts["boosters"]
    need["serial stages"] = counts["stages"]
    need["OG_MAX_CONFIGS"] = len(configs)
    need["OG_MAX_MOUNTS"] = counts["mounts"]
    need["OG_MAX_RECOVERY"] = counts["recovery"]
    need["OG_MAX_AERO_BODIES"] = counts["bodies"]
    need["OG_MAX_AERO_FINS"] = counts["fins"]
    need["OG_MAX_AERO_PROTRUSIONS"] = counts["protrusions"]
    need["OG_MAX_AERO_TABLES"] = counts["tables"]
    need["OG_MAX_CONFIG_EVENTS"] = max(events.values()) if events else 0
    need["OG_MAX_WIND_LEVELS"] = wind
    need["strings"] = sorted(strings)
    return need


def strip_delay(designation):
    """og_io_strip_delay: "C6-5" is "C6"."""
    i = designation.rfind("-")
    return designation[:i] if i > 0 and re.fullmatch(r"[0-9P]+", designation[i + 1:] or "x") else designation


def eng_motors(path):
    """(manufacturer, designation, delays, points) of each motor of a RASP .eng file."""
    motors = []
    cur = None
    with open(path, "rb") as f:
        for raw in f.read().decode("latin-1").splitlines():
            line = raw.split(";", 1)[0].strip()
            if not line:
                continue
            fields = line.split()
            try:
                t, _ = float(fields[0]), float(fields[1])
                if len(fields) == 2 and cur is not None:
                    cur[3].append(t)
                    continue
            except (ValueError, IndexError):
                pass
            if len(fields) == 7:
                delays = [d for d in fields[3].split("-") if d]
                cur = (fields[6], strip_delay(fields[0]), len(delays), [])
                motors.append(cur)
    return motors


def rse_motors(path):
    motors = []
    root = ET.parse(path).getroot()
    for eng in root.iter("engine"):
        data = eng.find("data")
        times = sorted(float(p.get("t")) for p in data.iter("eng-data")) if data is not None else []
        delays = [d for d in (eng.get("delays") or "").split(",") if d.strip()]
        motors.append((eng.get("mfg") or "", eng.get("code") or "", len(delays), times))
    return motors


def measure_motor(path):
    motors = rse_motors(path) if path.lower().endswith(".rse") else eng_motors(path)
    need = {}
    for mfg, code, delays, times in motors:
        pts = len(times) + (1 if times and times[0] != 0 else 0)
        for key, v in (("OG_MAX_CURVE_POINTS", pts), ("OG_MAX_MOTOR_DELAYS", delays),
                       ("OG_MAX_NAME", max(len(mfg.encode("utf-8")), len(code.encode("utf-8"))) + 1)):
            need[key] = max(need.get(key, 0), v)
    return need


def files(paths):
    for p in paths:
        if os.path.isdir(p):
            for dirpath, _, names in os.walk(p):
                for n in sorted(names):
                    yield os.path.join(dirpath, n)
        else:
            yield p


# limits held to the corpus maxima only, not four times them
AT_LEAST_MAX = {"OG_MAX_NAME", "OG_MAX_MOTOR_DELAYS"}


def check(exe, best):
    have = {}
    for line in subprocess.run([exe], check=True, capture_output=True, text=True).stdout.splitlines():
        name, value = line.split()
        have[name] = int(value)
    bad = 0
    for k in sorted(best):
        if not k.startswith("OG_"):
            continue
        v, f = best[k]
        need = v if k in AT_LEAST_MAX else 4 * v
        ok = have.get(k, -1) >= need
        print("%-4s %-26s %6d, needs %6d (%s %d in %s)" % ("ok" if ok else "FAIL", k, have.get(k, -1), need,
                                                          "the maximum" if k in AT_LEAST_MAX else "4 x",
                                                          v, f))
        bad += not ok
    return 1 if bad else 0


def main():
    argv = sys.argv[1:]
    exe = None
    if "--check" in argv:
        i = argv.index("--check")
        if i + 1 >= len(argv):
            print("usage: tools/corpus-limits.py --check PRINT_LIMITS [DIR_OR_FILE ...]", file=sys.stderr)
            return 2
        exe = argv[i + 1]
        del argv[i:i + 2]
    args = [a for a in argv if not a.startswith("--")]
    table = "--table" in argv
    if not args:
        if not os.path.isdir(SHARED):
            print("skipped: %s is absent (give the designs and motor folders as arguments)" % SHARED)
            return 77
        args = [os.path.join(SHARED, "designs"), os.path.join(SHARED, "wild"), os.path.join(SHARED, "motors")]
    builtin = builtin_strings()
    if "--text" in argv:
        for path in args:
            for b in measure_design(path, builtin)["strings"]:
                print(b.decode("utf-8"))
        return 0
    best = {}
    designs = motors = 0
    for path in sorted(files(args)):
        low = path.lower()
        if low.endswith(".ork"):
            need = measure_design(path, builtin)
            del need["strings"]
            designs += 1
        elif low.endswith((".eng", ".rse")):
            try:
                need = measure_motor(path)
            except ET.ParseError as e:
                print("note: %s: not read (%s)" % (path, e), file=sys.stderr)
                continue
            motors += 1
        else:
            continue
        for k, v in need.items():
            if k not in best or v > best[k][0]:
                best[k] = (v, os.path.basename(path))
    print("%d designs, %d motor files" % (designs, motors))
    if exe:
        return check(exe, best)
    if table:
        print("| limit | corpus maximum | file |")
        print("|---|---|---|")
    for k in sorted(best, key=lambda k: (not k.startswith("OG_"), k)):
        v, f = best[k]
        print(("| %s | %d | %s |" if table else "%-44s %6d  %s") % (k, v, f))
    return 0


if __name__ == "__main__":
    sys.exit(main())
