#!/usr/bin/env python3
"""OpenRocket as a differential oracle: mutants of small designs, asked of OpenRocket and of ogive.

The base designs are tests/data/oracle/base-*.ork (written by hand for this). Each mutant changes one
thing of one base: a numeric field of a component set to zero, negative, tiny, huge or a bound
OpenRocket's setters clamp to; an enumerated field set to each of its values; a structural choice (a
part removed, moved under another parent, a stage of nothing but its motor); a simulation option (rod
angle and direction of both signs, wind, events and delays). The mutants are made again from their
description whenever they are needed, so only the descriptions and OpenRocket's answers are kept:

  tools/oracle-diff.py generate DATADIR                 the mutant list DATADIR/mutants.jsonl (no answers)
  tools/oracle-diff.py ask-openrocket DATADIR           OpenRocket's answers into it (needs java and the
                                                        oracle build: ORBENCH_HOME, default /work/oracle;
                                                        tools/oracle/OracleBatch.java, one JVM for all)
  tools/oracle-diff.py check OGIVE DATADIR [--report]   ogive held to the answers (the test oracle-diff)

OpenRocket's answer for a mutant: does it load (and its load warnings), the mutated value as
OpenRocket saves the design again (what it normalised it to), and the first simulation flown with
seed 1 (apogee, flight time, events, landing point). ogive is held to the same decision: a mutant
OpenRocket loads, ogive loads; one it flies, ogive flies with the apogee within TOL_APOGEE under
--drag openrocket (the drag-openrocket test's tolerance) and its main flight turning to tumble where
OpenRocket's does; where OpenRocket saved another value than the mutant's, ogive warns. A disagreement that is traced and left is listed in KNOWN with its cause;
the check fails on any other, and on a KNOWN one that no longer disagrees (remove it then).
Exit 77 when python3's modules or the data are missing.
"""
import copy
import json
import math
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

TOL_APOGEE = 0.01   # the drag-openrocket test's tolerance (OpenRocket's own re-flights: 0.5 %, doubled)
FLOOR_M = 1.0       # m: an apogee of a few metres is held to 1 m

# ---- the mutants ----

NUMERIC = {
    "nosecone": ["length", "thickness", "shapeparameter", "aftshoulderlength", "aftshoulderradius"],
    "bodytube": ["length", "thickness", "radius"],
    "trapezoidfinset": ["fincount", "thickness", "rootchord", "tipchord", "sweeplength", "height", "cant",
                        "position"],
    "freeformfinset": ["fincount", "thickness", "cant", "position"],
    "innertube": ["position", "length", "outerradius", "thickness", "overhang"],
    "parachute": ["position", "cd", "diameter", "deploydelay", "deployaltitude", "linelength"],
}
ENUMS = {
    "shape": ["conical", "ellipsoid", "haack", "spline"],
    "crosssection": ["square", "rounded", "airfoil", "wedge"],
    "finish": ["rough", "mirror"],
    "deployevent": ["launch", "ejection", "apogee", "altitude", "never", "lowerstageseparation"],
    "ignitionevent": ["automatic", "launch", "ejection", "burnout", "never"],
    "separationevent": ["launch", "ejection", "burnout", "never"],
}
CONDITIONS = {
    "launchrodangle": ["-75", "-60", "-10", "10", "60", "75"],
    "launchroddirection": ["-90", "450"],
    "launchrodlength": ["0", "-1", "3"],
    "windaverage": ["0", "8", "-2"],
    "windturbulence": ["0.2", "-0.1"],
    "winddirection": ["-1.5707963267948966", "3.141592653589793"],
    "launchaltitude": ["1500"],
    "timestep": ["0.05", "0"],
}


def steps(root, target):
    """The path of target from root as [(tag, index among siblings of that tag), ...]."""
    def walk(node, path):
        if node is target:
            return path
        count = {}
        for ch in node:
            i = count.get(ch.tag, 0)
            count[ch.tag] = i + 1
            found = walk(ch, path + [(ch.tag, i)])
            if found is not None:
                return found
        return None
    return walk(root, [])


def find(root, path):
    node = root
    for tag, i in path:
        kids = [c for c in node if c.tag == tag]
        if i >= len(kids):
            return None
        node = kids[i]
    return node


def numeric_values(v):
    """Zero, negative and huge."""
    out = ["0", repr(-v if v else -1.0), repr(v * 1e4 if v else 1e3)]
    return list(dict.fromkeys(out))


def generate(datadir):
    mutants = []
    bases = sorted(f for f in os.listdir(datadir) if f.startswith("base-") and f.endswith(".ork"))
    for base in bases:
        tree = ET.parse(os.path.join(datadir, base))
        root = tree.getroot()
        # what each base is there for: the single-stage one every field and option; the free-form one
        # its fins; the two-stage one its booster (and the stage itself)
        stages = root.findall("./rocket/subcomponents/stage")
        scope = root
        if base != "base-single.ork":
            scope = root.find(".//freeformfinset") if root.find(".//freeformfinset") is not None else stages[-1]
        for comp in scope.iter():
            fields = NUMERIC.get(comp.tag)
            name = comp.findtext("name") or comp.tag
            if fields:
                for f in fields:
                    el = comp.find(f)
                    if el is None:
                        continue
                    try:
                        v = float(el.text)
                    except (TypeError, ValueError):
                        continue
                    values = numeric_values(v)
                    if f == "fincount":
                        values = ["0", "1", "8", "9"]
                    if f == "cant":
                        values = ["-20", "16"]
                    if f == "shapeparameter":
                        values = ["-1", "2"]
                    for val in values:
                        mutants.append({"base": base, "op": "set", "path": steps(root, el), "value": val,
                                        "what": "%s '%s' %s = %s" % (comp.tag, name, f, val)})
            for f, values in ENUMS.items():
                el = comp.find(f) if comp.tag not in ("conditions",) else None
                if el is None or comp.tag in ("finpoints",):
                    continue
                for val in values:
                    if val != el.text:
                        mutants.append({"base": base, "op": "set", "path": steps(root, el), "value": val,
                                        "what": "%s '%s' %s = %s" % (comp.tag, name, f, val)})
        # structural choices
        for comp in scope.iter():
            name = comp.findtext("name")
            if comp.tag in ("trapezoidfinset", "freeformfinset", "parachute", "innertube") and name:
                mutants.append({"base": base, "op": "delete", "path": steps(root, comp),
                                "what": "%s '%s' removed" % (comp.tag, name)})
            if comp.tag == "parachute" and name:
                nose = root.find(".//nosecone")
                if nose is not None:
                    mutants.append({"base": base, "op": "move", "path": steps(root, comp),
                                    "to": steps(root, nose), "what": "parachute '%s' moved into the nose cone" % name})
        if len(stages) > 1:
            mutants.append({"base": base, "op": "massless", "path": steps(root, stages[-1]),
                            "what": "stage '%s' of nothing but its motor (every material of density 0)"
                                    % stages[-1].findtext("name")})
            mutants.append({"base": base, "op": "empty-stage", "path": steps(root, stages[-1]),
                            "what": "stage '%s' emptied: its components removed" % stages[-1].findtext("name")})
        for el in root.iter("finpoints"):
            pts = list(el)
            # a point on the root line outside the root chord; a first point off (0, 0); points beyond 2.5 m
            mutants.append({"base": base, "op": "points", "path": steps(root, el),
                            "value": [[-0.01, 0], [0, 0], [0.025, 0.03], [0.05, 0.03], [0.05, 0]],
                            "what": "free-form fin point on the root line ahead of the root chord"})
            mutants.append({"base": base, "op": "points", "path": steps(root, el),
                            "value": [[0, 0], [0.025, 0.03], [0.05, 0.03], [0.05, 0], [0.07, 0]],
                            "what": "free-form fin point on the root line behind the root chord"})
            mutants.append({"base": base, "op": "points", "path": steps(root, el),
                            "value": [[0.01, 0.002], [0.035, 0.032], [0.06, 0.032], [0.06, 0.002]],
                            "what": "free-form fin outline not starting at (0, 0)"})
            mutants.append({"base": base, "op": "points", "path": steps(root, el),
                            "value": [[0, 0], [0.025, 0.03], [0.05, 0.03], [0.05, 0.001]],
                            "what": "free-form fin last point 1 mm off the root line"})
            mutants.append({"base": base, "op": "points", "path": steps(root, el),
                            "value": [[0, 0], [0.025, 0.03], [0.03, -0.005], [0.05, 0.03], [0.05, 0]],
                            "what": "free-form fin interior point below the root line"})
            del pts
        # simulation options
        cond = root.find("./simulations/simulation/conditions")
        if cond is not None and base == "base-single.ork":
            for f, values in CONDITIONS.items():
                el = cond.find(f)
                if el is None:
                    continue
                for val in values:
                    mutants.append({"base": base, "op": "set", "path": steps(root, el), "value": val,
                                    "what": "conditions %s = %s" % (f, val)})
        for el in scope.iter("delay"):
            for val in ["0", "-1", "100"]:
                mutants.append({"base": base, "op": "set", "path": steps(root, el), "value": val,
                                "what": "motor delay = %s" % val})
    # added later: at the end, so that the earlier mutants keep their ids (and answers)
    ff = "base-freeform.ork"
    root = ET.parse(os.path.join(datadir, ff)).getroot()
    pts = steps(root, root.find(".//finpoints"))
    for value, what in (
            ([[0, 0], [0.025, 0.03], [0.06, 0.03], [0.06, 0], [0.05, 0]],
             "free-form fin root-line point behind the last point (the last edge runs forward on the root)"),
            ([[0, 0], [0.02, 0.03], [0.05, 0.03], [0.05, 0], [0.03, 0], [0.04, 0]],
             "free-form fin outline running back and forth on the root line"),
            ([[0, 0], [0.025, 0.03], [0.05, 0.03], [0.05, 0.0], [0.06, 0.0]],
             "free-form fin root-line point inside the chord, the last behind it")):
        mutants.append({"base": ff, "op": "points", "path": pts, "value": value, "what": what})
    # added later still: the two-stage base's sustainer, its separation and its options, and parts moved
    # between its stages
    ts = "base-two-stage.ork"
    root = ET.parse(os.path.join(datadir, ts)).getroot()
    stages = root.findall("./rocket/subcomponents/stage")
    sus_mount = stages[0].find(".//innertube/motormount")
    boo_stage = stages[-1]
    for f, values in (("ignitionevent", ["launch", "burnout", "never"]),
                      ("ignitiondelay", ["0.5", "-1", "3"])):
        el = sus_mount.find(f)
        for val in values:
            mutants.append({"base": ts, "op": "set", "path": steps(root, el), "value": val,
                            "what": "sustainer motormount %s = %s" % (f, val)})
    for val in ["0.5", "-1", "5"]:
        mutants.append({"base": ts, "op": "set", "path": steps(root, boo_stage.find("separationdelay")),
                        "value": val, "what": "stage 'Booster' separationdelay = %s" % val})
    mutants.append({"base": ts, "op": "set", "path": steps(root, boo_stage.find("separationevent")),
                    "value": "upperignition", "what": "stage 'Booster' separationevent = upperignition"})
    el = sus_mount.find("motor/delay")
    for val in ["0", "-1", "100"]:
        mutants.append({"base": ts, "op": "set", "path": steps(root, el), "value": val,
                        "what": "sustainer motor delay = %s" % val})
    chute = root.find(".//parachute")
    mutants.append({"base": ts, "op": "move", "path": steps(root, chute), "to": steps(root, boo_stage.find(".//bodytube")),
                    "what": "parachute '%s' moved into the booster's tube" % chute.findtext("name")})
    for el, what in ((stages[0].find(".//trapezoidfinset"), "sustainer fins"),
                     (stages[0].find(".//innertube"), "sustainer mount")):
        mutants.append({"base": ts, "op": "delete", "path": steps(root, el), "what": "%s removed" % what})
    cond = root.find("./simulations/simulation/conditions")
    for f, values in (("launchrodangle", ["-10", "10"]), ("launchroddirection", ["-90"]),
                      ("windaverage", ["6", "-4"]), ("winddirection", ["-1.5707963267948966"]),
                      ("windturbulence", ["0.1"])):
        for val in values:
            mutants.append({"base": ts, "op": "set", "path": steps(root, cond.find(f)), "value": val,
                            "what": "two-stage conditions %s = %s" % (f, val)})
    # added later again: mutants of the multi-stage reference designs themselves (their stages'
    # separations, their mounts' ignitions, their motors' delays, their first simulation's options, their
    # boosters emptied, weightless or without fins); held to only where ../shared/reference is there
    for ref in REFERENCE_DESIGNS:
        try:
            root = parse_base(datadir, ref)
        except OSError:
            continue
        stages = root.findall("./rocket/subcomponents/stage")
        for k, st in enumerate(stages[1:], 2):
            sname = st.findtext("name")
            el = st.find("separationevent")
            if el is not None:
                for val in ("launch", "ejection", "burnout", "upperignition", "never"):
                    if val != el.text:
                        mutants.append({"base": ref, "op": "set", "path": steps(root, el), "value": val,
                                        "what": "stage %d '%s' separationevent = %s" % (k, sname, val)})
            el = st.find("separationdelay")
            if el is not None:
                for val in ("0.5", "-1", "3"):
                    mutants.append({"base": ref, "op": "set", "path": steps(root, el), "value": val,
                                    "what": "stage %d '%s' separationdelay = %s" % (k, sname, val)})
        for j, mm in enumerate(root.iter("motormount"), 1):
            el = mm.find("ignitionevent")
            if el is not None:
                for val in ("launch", "burnout", "never"):
                    if val != el.text:
                        mutants.append({"base": ref, "op": "set", "path": steps(root, el), "value": val,
                                        "what": "motor mount %d ignitionevent = %s" % (j, val)})
            el = mm.find("ignitiondelay")
            if el is not None:
                for val in ("0.5", "2"):
                    mutants.append({"base": ref, "op": "set", "path": steps(root, el), "value": val,
                                    "what": "motor mount %d ignitiondelay = %s" % (j, val)})
            el = mm.find("motor/delay")
            if el is not None:
                for val in ("0", "100"):
                    if val != el.text:
                        mutants.append({"base": ref, "op": "set", "path": steps(root, el), "value": val,
                                        "what": "motor mount %d's first motor delay = %s" % (j, val)})
        cond = root.find("./simulations/simulation/conditions")
        for f, values in (("launchrodangle", ["-10", "10", "75"]), ("launchroddirection", ["-90"]),
                          ("windaverage", ["0", "6"]), ("windturbulence", ["0"])):
            el = cond.find(f) if cond is not None else None
            if el is not None:
                for val in values:
                    mutants.append({"base": ref, "op": "set", "path": steps(root, el), "value": val,
                                    "what": "conditions %s = %s" % (f, val)})
        for k, st in enumerate(stages[1:], 2):
            sname = st.findtext("name")
            mutants.append({"base": ref, "op": "massless", "path": steps(root, st),
                            "what": "stage %d '%s' of nothing but its motor (every material of density 0)" % (k, sname)})
            mutants.append({"base": ref, "op": "empty-stage", "path": steps(root, st),
                            "what": "stage %d '%s' emptied: its components removed" % (k, sname)})
            for fins in st.iter("trapezoidfinset"):
                mutants.append({"base": ref, "op": "delete", "path": steps(root, fins),
                                "what": "stage %d '%s': fins '%s' removed" % (k, sname, fins.findtext("name"))})
    for k, m in enumerate(mutants):
        m["id"] = "m%04d" % (k + 1)
    return mutants


# The reference designs mutated too (relative to the repository's root; absent: their mutants skipped).
REFERENCE = os.path.join("..", "shared", "reference")
REFERENCE_DESIGNS = ["ref:designs/or24-two-stage-high-power-rocket.ork", "ref:designs/v1-three-stage-rocket.ork",
                     "ref:designs/or24-parallel-booster-staging.ork", "ref:designs/or24-airstart-timing.ork"]


def base_path(datadir, base):
    """A base's file: tests/data/oracle/base-*.ork, or ref:PATH under ../shared/reference."""
    if base.startswith("ref:"):
        root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
        return os.path.join(root, REFERENCE, base[4:])
    return os.path.join(datadir, base)


def parse_base(datadir, base):
    """A base's XML root, from a plain or zipped .ork."""
    import zipfile
    path = base_path(datadir, base)
    if zipfile.is_zipfile(path):
        with zipfile.ZipFile(path) as z:
            name = [n for n in z.namelist() if n.endswith(".ork")][0]
            return ET.fromstring(z.read(name))
    return ET.parse(path).getroot()


def make(datadir, m):
    """The mutant's XML text."""
    root = parse_base(datadir, m["base"])
    node = find(root, m["path"])
    if node is None:
        raise ValueError("%s: no element at %s" % (m["id"], m["path"]))
    parent = find(root, m["path"][:-1])
    if m["op"] == "set":
        node.text = m["value"]
    elif m["op"] == "delete":
        parent.remove(node)
    elif m["op"] == "move":
        parent.remove(node)
        to = find(root, m["to"])
        subs = to.find("subcomponents")
        if subs is None:
            subs = ET.SubElement(to, "subcomponents")
        subs.append(node)
    elif m["op"] == "massless":
        for mat in node.iter("material"):
            mat.set("density", "0.0")
    elif m["op"] == "empty-stage":
        subs = node.find("subcomponents")
        for ch in list(subs):
            subs.remove(ch)
    elif m["op"] == "points":
        for ch in list(node):
            node.remove(ch)
        for x, y in m["value"]:
            p = ET.SubElement(node, "point")
            p.set("x", repr(float(x)))
            p.set("y", repr(float(y)))
    else:
        raise ValueError("%s: unknown op %s" % (m["id"], m["op"]))
    return ET.tostring(root, encoding="unicode")


def write_mutants(datadir, mutants, outdir):
    paths = []
    for m in mutants:
        p = os.path.join(outdir, m["id"] + ".ork")
        with open(p, "w") as f:
            f.write("<?xml version='1.0' encoding='utf-8'?>\n" + make(datadir, m))
        paths.append(p)
    return paths


def load(datadir):
    with open(os.path.join(datadir, "mutants.jsonl")) as f:
        return [json.loads(line) for line in f if line.strip()]


def save(datadir, mutants):
    with open(os.path.join(datadir, "mutants.jsonl"), "w") as f:
        for m in mutants:
            f.write(json.dumps(m, sort_keys=True) + "\n")


# ---- OpenRocket's answers ----

def saved_value(saved_path, m):
    """The mutated element's text as OpenRocket saved the design (None: not there)."""
    if m["op"] != "set" or not os.path.exists(saved_path):
        return None
    import zipfile
    try:
        if zipfile.is_zipfile(saved_path):
            with zipfile.ZipFile(saved_path) as z:
                text = z.read("rocket.ork").decode("utf-8")
        else:
            import gzip
            with open(saved_path, "rb") as f:
                data = f.read()
            text = (gzip.decompress(data) if data[:2] == b"\x1f\x8b" else data).decode("utf-8")
        node = find(ET.fromstring(text), m["path"])
    except (ET.ParseError, OSError, KeyError):
        return None
    return None if node is None else node.text


def priority(m):
    """Which mutants OpenRocket is asked first: the multi-stage ones, the simulation options and the
    structural choices."""
    if m["base"] == "base-two-stage.ork":
        return -1
    if "conditions" in m["what"] or m["op"] in ("massless", "empty-stage", "points", "move", "delete"):
        return 0
    if "thickness" in m["what"] or "separationevent" in m["what"] or "delay" in m["what"]:
        return 1
    return 2


def answer(a, m, sdir):
    """A mutant's answer from OracleBatch's line."""
    r = {"loads": a["loads"]}
    if a["loads"]:
        r["warnings"] = a.get("load_warnings", [])
        r["saved_value"] = saved_value(os.path.join(sdir, m["id"] + ".ork"), m)
        flew = a.get("sim_error") is None and a.get("apogee_m") is not None and a.get("apogee_m") > 0
        r["flies"] = bool(flew)
        for k in ("apogee_m", "flight_time_s", "sim_error", "events", "landing_x_m", "landing_y_m", "motors_copied"):
            if k in a:
                r[k] = a[k]
    else:
        r["error"] = a.get("error")
    return r


def openrocket_flies(orr):
    """OpenRocket flew it: an apogee, no exception, and not ended by its own abort (SIM_ABORT: unstable
    under thrust, no lift-off ...)."""
    return bool(orr.get("flies")) and "SIM_ABORT" not in orr.get("events", [])


def ask_openrocket(datadir):
    home = os.environ.get("ORBENCH_HOME", "/work/oracle")
    here = os.path.dirname(os.path.abspath(__file__))
    everything = load(datadir)
    mutants = [m for m in everything if "openrocket" not in m] # the others are answered already
    cp = "%s/dist/openrocket-core.jar:%s/lib/*" % (home, home)
    with tempfile.TemporaryDirectory(prefix="oracle-diff-") as tmp:
        classes, mdir, sdir = os.path.join(tmp, "classes"), os.path.join(tmp, "m"), os.path.join(tmp, "saved")
        for d in (classes, mdir, sdir):
            os.mkdir(d)
        subprocess.run(["javac", "-nowarn", "-d", classes, "-cp", cp, os.path.join(here, "oracle", "OracleBatch.java")],
                       check=True)
        paths = write_mutants(datadir, mutants, mdir)
        # the answers as they come (a line a mutant), kept in the file every few, so that a run cut
        # short (Ctrl-C) keeps what it has; asked in order of PRIORITY
        by_id = {m["id"]: m for m in mutants}
        order = sorted(range(len(mutants)), key=lambda k: (priority(mutants[k]), k))
        listing = os.path.join(tmp, "list")
        with open(listing, "w") as f:
            f.write("\n".join(paths[k] for k in order) + "\n")
        done = 0
        with open(listing) as stdin:
            proc = subprocess.Popen(["java", "-Dlogback.configurationFile=%s/bench/logback.xml" % home, "-cp",
                                     cp + ":" + classes, "OracleBatch", sdir], stdin=stdin,
                                    stdout=subprocess.PIPE, text=True)
            try:
                for line in proc.stdout:
                    if not line.startswith("{"):
                        continue
                    a = json.loads(line)
                    m = by_id[a["file"][:-4]]
                    m["openrocket"] = answer(a, m, sdir)
                    done += 1
                    print("%s answered (%d of %d)" % (m["id"], done, len(paths)), flush=True)
                    if done % 5 == 0:
                        save(datadir, everything)
            except KeyboardInterrupt:
                pass
            finally:
                proc.kill()
                try:
                    proc.wait()
                except KeyboardInterrupt:
                    pass
    save(datadir, everything)
    print("%d mutants, %d asked now, %d answered" % (len(everything), len(mutants),
                                                     sum(1 for m in everything if "openrocket" in m)))


# ---- ogive held to them ----

def ask_ogive(ogive, path):
    p = subprocess.run([ogive, "sim", path, "--sim", "1", "--json", "--drag", "openrocket", "--seed", "1"],
                       capture_output=True, text=True)
    try:
        d = json.loads(p.stdout)
    except ValueError:
        return {"loads": False, "error": (p.stderr or p.stdout).strip()[-300:]}
    s = d.get("simulations", [{}])[0]
    r = {"loads": True, "warnings": d.get("load_warnings", []), "status": s.get("status"),
         "note": s.get("note", ""), "error": s.get("error", "")}
    og = s.get("ogive") or {}
    r["apogee_m"] = og.get("apogee_m")
    r["flies"] = s.get("status") == "ok" and (og.get("apogee_m") or 0) > 0
    # the main flight turning to tumble (a separated stage's tumbling is its own branch's)
    r["tumbles"] = any(e.get("type") == "tumble" and e.get("branch") == 0 for e in s.get("events") or [])
    return r


def numeric_differs(a, b):
    try:
        x, y = float(a), float(b)
    except (TypeError, ValueError):
        return a != b
    return not (x == y or abs(x - y) <= 1e-9 * max(abs(x), abs(y)))


def verdict(m, og):
    """None when ogive agrees with OpenRocket on the mutant, else what differs."""
    orr = m["openrocket"]
    if orr["loads"] != og["loads"]:
        return "OpenRocket %s it, ogive %s" % ("loads" if orr["loads"] else "refuses",
                                              "loads" if og["loads"] else "refuses: " + og.get("error", ""))
    if not orr["loads"]:
        return None
    if openrocket_flies(orr) and not og["flies"]:
        return "OpenRocket flies it (apogee %.2f m), ogive does not: %s %s" % (
            orr["apogee_m"], og.get("status"), og.get("error") or og.get("note"))
    if openrocket_flies(orr) and og["flies"]:
        a, b = og["apogee_m"], orr["apogee_m"]
        if abs(a - b) > max(TOL_APOGEE * abs(b), FLOOR_M):
            return "apogee %.2f m, OpenRocket's %.2f m (%+.2f %%)" % (a, b, 100 * (a - b) / b)
        if ("TUMBLE" in orr.get("events", [])) != og.get("tumbles", False):
            return "OpenRocket's rocket %s, ogive's %s" % (
                "tumbles" if "TUMBLE" in orr.get("events", []) else "does not tumble",
                "does" if og.get("tumbles") else "does not")
    if not openrocket_flies(orr) and og["flies"] and (og["apogee_m"] or 0) > FLOOR_M:
        return "ogive flies it to %.2f m, OpenRocket does not (%s)" % (
            og["apogee_m"], orr.get("sim_error") or "its flight aborted at %.2f s" % orr.get("flight_time_s", 0))
    if m["op"] == "set" and orr.get("saved_value") is not None and numeric_differs(orr["saved_value"], m["value"]):
        field = m["path"][-1][0]
        period = {"launchroddirection": 360.0, "winddirection": 2 * math.pi}.get(field)
        if period and abs(math.remainder(float(orr["saved_value"]) - float(m["value"]), period)) < 1e-9:
            return None  # the same direction written within one turn: nothing to warn about
        if not og["warnings"]:
            return "OpenRocket saves %s as %s, ogive takes it without a warning" % (m["value"], orr["saved_value"])
    return None


# Disagreements traced and left, each with its cause (docs/acceptance.md has the classes taken).
BOUNDS = ("a size beyond any rocket's (docs/bounds.md): OpenRocket takes it, ogive refuses it as no real rocket "
          "has it")
NEG_WALL = ("a negative body tube wall: OpenRocket loads it and its flight fails (BugException: a negative "
            "inertia); refused, as no real rocket has one")
KNOWN = {
    "m0038": BOUNDS, "m0095": BOUNDS, "m0101": BOUNDS, "m0104": BOUNDS,
    "m0040": NEG_WALL, "m0145": NEG_WALL,
    "m0103": "a negative parachute line length: OpenRocket keeps it (a negative line mass, 361 m against 346 m); "
             "refused, as no real rocket has one",
    "m0206": "a negative ignition delay of the sustainer (-1 s): OpenRocket lights the motor at its event minus "
             "1 s, already past, so its thrust curve starts 1 s in (the boost lost) while its burnout is still a "
             "whole burn later (362.8 m against 536.6 m); refused, as no real rocket has one",
}


def check(ogive, datadir, report):
    try:
        mutants = load(datadir)
    except OSError as e:
        print("skipped: %s" % e)
        return 77
    mutants = [m for m in mutants if "openrocket" in m]
    absent = [m for m in mutants if not os.path.exists(base_path(datadir, m["base"]))]
    if absent:
        print("skipped: %d mutants of designs not here (%s)" % (len(absent), ", ".join(
            sorted(set(m["base"] for m in absent)))))
        mutants = [m for m in mutants if m not in absent]
    bad, agree, accepted, known_ok = [], 0, 0, []
    with tempfile.TemporaryDirectory(prefix="oracle-diff-") as tmp:
        paths = write_mutants(datadir, mutants, tmp)
        for m, p in zip(mutants, paths):
            og = ask_ogive(ogive, p)
            v = verdict(m, og)
            accepted += m["openrocket"]["loads"]
            if v is None:
                agree += 1
                if m["id"] in KNOWN:
                    known_ok.append(m["id"])
            elif m["id"] in KNOWN:
                if report:
                    print("known   %s %-60s %s  [%s]" % (m["id"], m["what"], v, KNOWN[m["id"]]))
            else:
                bad.append((m, v))
                print("DIFFERS %s %-60s %s" % (m["id"], m["what"], v))
    print("README[oracle]: %d mutants tried, %d loaded by OpenRocket, %d on which ogive agrees (%.1f %%);"
          % (len(mutants), accepted, agree, 100.0 * agree / max(len(mutants), 1)))
    print("README[oracle]: %d disagreements traced and left (tools/oracle-diff.py KNOWN), %d not."
          % (len(mutants) - agree - len(bad), len(bad)))
    for k in known_ok:
        print("AGREES NOW %s: remove it from KNOWN" % k)
    return 1 if bad or known_ok else 0


def main(argv):
    if len(argv) >= 2 and argv[0] == "generate":
        datadir = argv[1]
        old = {}
        if os.path.exists(os.path.join(datadir, "mutants.jsonl")):
            old = {m["id"]: m for m in load(datadir)}
        mutants = generate(datadir)
        for m in mutants:
            o = old.get(m["id"])
            # compared as JSON holds them (a path's steps are lists there, tuples here)
            if o and "openrocket" in o and {k: o.get(k) for k in m} == json.loads(json.dumps(m)):
                m["openrocket"] = o["openrocket"]
        save(datadir, mutants)
        print("%d mutants" % len(mutants))
        return 0
    if len(argv) >= 2 and argv[0] == "ask-openrocket":
        ask_openrocket(argv[1])
        return 0
    if len(argv) >= 3 and argv[0] == "check":
        return check(argv[1], argv[2], "--report" in argv)
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
