#!/usr/bin/env python3
"""OpenRocket as an oracle for RockSim files: mutants of the five visible .rkt designs, imported by
OpenRocket and by ogive (docs/rocksim.md, section 8).

The mutants are made again from their description whenever they are needed (from
../shared/reference/rocksim, which stays out of the project), so only the descriptions and OpenRocket's
figures are kept, in tests/data/oracle-rkt/answers.jsonl:

  tools/oracle-rkt.py generate OUTDIR                  write every mutant as OUTDIR/ID.rkt
  tools/oracle-rkt.py ask-openrocket DATADIR           OpenRocket's import of each (rkt.sh, one JVM;
                                                       ORBENCH_HOME, default /work/oracle) into
                                                       DATADIR/answers.jsonl
  tools/oracle-rkt.py check FIGURES DATADIR [--report] ogive held to the answers (the test oracle-rkt;
                                                       FIGURES is tests' rkt_figures program)

A mutant changes one thing of one base file: a part's location mode (from the front or the back of its
parent, from the nose tip, an unknown one), its position, a numeric field set to zero, negative or huge,
a fin set moved onto a transition or the nose cone, stage parts wrapped in (nested) sub-assemblies, tube
fins added or changed, a pod moved, an element removed, a number garbled, the XML broken.

ogive is held to OpenRocket's decision (a mutant OpenRocket imports, ogive imports; one it refuses, ogive
refuses) and, on every mutant both import, to the tolerances of tests/test_rocksim.c (docs/acceptance.md):
the component tree (kinds, names, fore ends within 0.1 mm), the structure's mass 1 %, CG and CP 1 % of
the length, CNa 2 %, CD at Mach 0.3 5 %. A disagreement traced and left is listed in KNOWN with its
cause; the check fails on any other, and on a KNOWN one that no longer disagrees.
Exit 0 passed, 1 failed, 77 skipped (the reference files absent).
"""
import fnmatch
import json
import os
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BASES = ["rocksim-BodyTubeChildrenTest.rkt", "rocksim-PodTest.rkt", "rocksim-TubeFins1.rkt",
         "rocksim-rocksimTestRocket1.rkt", "rocksim-rocksimTestRocket3.rkt"]

TOL = {"x": 1e-4, "mass": 0.01, "cg": 0.01, "cp": 0.01, "cna": 0.02, "cd": 0.05}

HUGE = ("sizes no model rocket has (kilometre diameters): the drag parts leave the range of their fits "
        "differently (not traced further)")

FLOAT_ONLY = "(-Dreal=float) "

# Disagreements traced and left: (pattern of mutant ids, cause). The check fails on a disagreement no
# pattern covers, and on a pattern whose every mutant agrees (remove it then), but for those of the float
# build alone.
KNOWN = [
    ("*.no-design", "OpenRocket imports a RockSimDocument without a RocketDesign as an empty rocket; "
                    "ogive refuses it (nothing to fly: not a design)"),
    ("*.bodytube-Density1e6", "a density of 1e6 kg/m3 (44 times osmium's): ogive refuses what no material has, "
                              "OpenRocket takes it"),
    ("*.finset-RootChord-3.", "a negative root chord: OpenRocket's importer keeps it, and where the fins' mass is "
                              "computed (not overridden) its inertia is negative and the import throws "
                              "(BugException); ogive takes 0 with a warning, so it agrees where OpenRocket's mass "
                              "is overridden and imports what OpenRocket refuses"),
    ("*.finset-SemiSpan-3.", "a negative span: as a negative root chord"),
    ("*.finset-Thickness-3.", "a negative fin thickness: OpenRocket's mass calculation throws (negative "
                              "inertia), ogive imports it with the thickness taken as 0"),
    ("*.transition-RearDia1e6", HUGE),
    ("*.nosecone-BaseDia1e6", HUGE),
    ("*.bodytube-OD1e6", HUGE),
    ("*.nosecone-Len1e6", FLOAT_ONLY + "a nose cone a kilometre long: its volume and CP sums lose their "
                          "precision in float (the double build agrees)"),
    ("*.transition-Len1e6", FLOAT_ONLY + "a transition a kilometre long: as a nose cone a kilometre long"),
    ("PodTest.xb1e5-2", "a mass object placed 100 m from its parent: the CG 1.9 % of the length apart (not "
                        "traced further)"),
]

BODY = ("NoseCone", "BodyTube", "Transition")
PARTS = ("NoseCone", "BodyTube", "Transition", "FinSet", "CustomFinSet", "TubeFinSet", "Ring", "LaunchLug",
         "MassObject", "Parachute", "Streamer", "ExternalPod", "SubAssembly")


def reference_dir():
    return os.path.join(ROOT, "..", "shared", "reference", "rocksim")


def parents(root):
    return {c: p for p in root.iter() for c in p}


def parts(root, tag):
    """The parts of one kind, in document order (only under the stages' part lists)."""
    return [e for e in root.iter(tag) if e.find("Name") is not None]


def setf(e, field, value):
    """Set a field where it is (order matters to both readers) or before the part's AttachedParts."""
    f = e.find(field)
    if f is None:
        f = ET.Element(field)
        a = e.find("AttachedParts")
        idx = list(e).index(a) if a is not None else len(e)
        e.insert(idx, f)
    f.text = value


def attached(e):
    a = e.find("AttachedParts")
    if a is None:
        a = ET.SubElement(e, "AttachedParts")
    return a


def name(e):
    return (e.findtext("Name") or "").strip()


def fmt(v):
    return repr(float(v)) if not isinstance(v, str) else v


# ---- the mutants: each a function of a parsed base returning the changed tree, or None when the base
# has nothing to change; ids are stable (base, operation, argument) ----

def m_location(mode, which):
    def f(root):
        cands = [e for e in root.iter() if e.find("LocationMode") is not None and e.find("Xb") is not None
                 and e.tag not in ("ExternalPod",)]
        if which >= len(cands):
            return None
        setf(cands[which], "LocationMode", mode)
        return root
    return f


def m_xb(value, which):
    def f(root):
        cands = [e for e in root.iter() if e.find("Xb") is not None and e.tag not in BODY]
        if which >= len(cands):
            return None
        setf(cands[which], "Xb", value)
        return root
    return f


def m_field(tag, field, value, which=0):
    def f(root):
        cands = [e for e in parts(root, tag) if e.find(field) is not None]
        if which >= len(cands):
            return None
        setf(cands[which], field, value)
        return root
    return f


def m_remove(tag, field, which=0):
    def f(root):
        cands = [e for e in parts(root, tag) if e.find(field) is not None]
        if which >= len(cands):
            return None
        cands[which].remove(cands[which].find(field))
        return root
    return f


def m_fins_onto(target, mode):
    """The first fin set moved onto the last transition (or the nose cone) of the sustainer's body."""
    def f(root):
        par = parents(root)
        fins = [e for e in root.iter() if e.tag in ("FinSet", "CustomFinSet")]
        stage = root.find(".//Stage3Parts")
        tgts = [e for e in stage if e.tag == target] if stage is not None else []
        if not fins or not tgts:
            return None
        fin = fins[0]
        dest = tgts[-1] if target == "Transition" else tgts[0]
        par[fin].remove(fin)
        setf(fin, "LocationMode", mode)
        setf(fin, "Xb", "0." if mode != "1" else fmt(0.0))
        attached(dest).append(fin)
        return root
    return f


def m_subassembly(nested, count):
    """The sustainer's first `count` body parts wrapped in a sub-assembly (in a second one when nested)."""
    def f(root):
        stage = root.find(".//Stage3Parts")
        body = [e for e in stage if e.tag in BODY]
        if len(body) < count:
            return None
        where = list(stage).index(body[0])
        sub = ET.Element("SubAssembly")
        ET.SubElement(sub, "Name").text = "Sub-assembly"
        ET.SubElement(sub, "Xb").text = "0."
        ET.SubElement(sub, "LocationMode").text = "0"
        ap = ET.SubElement(sub, "AttachedParts")
        for e in body[:count]:
            stage.remove(e)
            ap.append(e)
        if nested:
            outer = ET.Element("SubAssembly")
            ET.SubElement(outer, "Name").text = "Outer sub-assembly"
            ET.SubElement(outer, "AttachedParts").append(sub)
            sub = outer
        stage.insert(where, sub)
        return root
    return f


TUBE_FINS = """<TubeFinSet><KnownMass>0.</KnownMass><Density>688.794</Density><Material>Cardboard</Material>
<Name>Added tube fins</Name><KnownCG>0.</KnownCG><UseKnownCG>0</UseKnownCG><Xb>{xb}</Xb><DensityType>0</DensityType>
<RadialLoc>0.</RadialLoc><RadialAngle>0.</RadialAngle><LocationMode>{mode}</LocationMode><OD>{od}</OD><ID>{id}</ID>
<Len>{len}</Len><FinishCode>0</FinishCode><TubeCount>{n}</TubeCount><AttachedParts></AttachedParts></TubeFinSet>"""


def m_tube_fins(od, idia, n, mode="2", xb="60.", length="50."):
    """Tube fins added at the back of the sustainer's last body tube (replacing its fins when asked)."""
    def f(root):
        stage = root.find(".//Stage3Parts")
        tubes = [e for e in stage if e.tag == "BodyTube"] if stage is not None else []
        if not tubes:
            return None
        t = tubes[-1]
        attached(t).append(ET.fromstring(TUBE_FINS.format(xb=xb, mode=mode, od=od, id=idia, len=length, n=n)))
        return root
    return f


def m_pod_move(mode, xb):
    def f(root):
        pods = [e for e in root.iter("ExternalPod")]
        if not pods:
            return None
        setf(pods[0], "LocationMode", mode)
        setf(pods[0], "Xb", xb)
        return root
    return f


def m_pod_onto_tube():
    """The first pod moved onto the sustainer's first body tube."""
    def f(root):
        par = parents(root)
        pods = [e for e in root.iter("ExternalPod")]
        stage = root.find(".//Stage3Parts")
        tubes = [e for e in stage if e.tag == "BodyTube"] if stage is not None else []
        if not pods or not tubes or par[pods[0]] is tubes[0].find("AttachedParts"):
            return None
        par[pods[0]].remove(pods[0])
        attached(tubes[0]).append(pods[0])
        return root
    return f


def m_text(fn):
    """A mutant of the file's text (garbled numbers, broken XML)."""
    fn.text_mutant = True
    return fn


def mutations():
    out = []
    for w in range(4):
        for mode in ("0", "1", "2", "7"):
            out.append(("loc%s-%d" % (mode, w), m_location(mode, w)))
    for w in range(3):
        for v in ("0.", "-25.", "1e5"):
            out.append(("xb%s-%d" % (v, w), m_xb(v, w)))
    for mode in ("0", "1", "2"):
        out.append(("fins-on-transition-mode%s" % mode, m_fins_onto("Transition", mode)))
        out.append(("fins-on-nose-mode%s" % mode, m_fins_onto("NoseCone", mode)))
    for nested in (False, True):
        for count in (1, 2, 3):
            out.append(("subassembly%s-%d" % ("-nested" if nested else "", count), m_subassembly(nested, count)))
    for od, idia, n in (("20.", "18.", "6"), ("20.", "0.", "4"), ("30.", "10.", "3"), ("20.", "19.5", "8")):
        out.append(("tubefins-od%s-id%s-n%s" % (od, idia, n), m_tube_fins(od, idia, n)))
    out.append(("tubefins-front", m_tube_fins("20.", "18.", "4", mode="0", xb="0.")))
    for field, vals in (("ID", ("0.", "-5.", "28.", "1e4")), ("OD", ("0.", "-5.", "1e4")),
                        ("TubeCount", ("0", "1", "-2", "40")), ("Len", ("0.", "-10.", "1e4"))):
        for v in vals:
            out.append(("tubefinset-%s%s" % (field, v), m_field("TubeFinSet", field, v)))
    for mode, xb in (("0", "30."), ("1", "200."), ("2", "10."), ("2", "-40.")):
        out.append(("pod-mode%s-xb%s" % (mode, xb), m_pod_move(mode, xb)))
    out.append(("pod-onto-tube", m_pod_onto_tube()))
    numeric = [("BodyTube", "Len"), ("BodyTube", "OD"), ("BodyTube", "ID"), ("NoseCone", "Len"),
               ("NoseCone", "BaseDia"), ("NoseCone", "WallThickness"), ("Transition", "Len"),
               ("Transition", "RearDia"), ("FinSet", "FinCount"), ("FinSet", "RootChord"), ("FinSet", "TipChord"),
               ("FinSet", "SemiSpan"), ("FinSet", "Thickness"), ("FinSet", "SweepDistance"),
               ("FinSet", "CantAngle"), ("MassObject", "KnownMass"), ("Ring", "OD"), ("Ring", "Len"),
               ("BodyTube", "Density"), ("Parachute", "Dia")]
    for tag, field in numeric:
        for v in ("0.", "-3.", "1e6"):
            out.append(("%s-%s%s" % (tag.lower(), field, v), m_field(tag, field, v)))
    for tag, field in (("BodyTube", "Len"), ("BodyTube", "OD"), ("NoseCone", "Len"), ("FinSet", "RootChord"),
                       ("FinSet", "FinCount"), ("Ring", "OD"), ("BodyTube", "Name"), ("NoseCone", "ShapeCode")):
        out.append(("%s-no-%s" % (tag.lower(), field), m_remove(tag, field)))
    for tag, field in (("BodyTube", "Len"), ("NoseCone", "Len"), ("FinSet", "FinCount"), ("BodyTube", "OD")):
        out.append(("%s-%s-garbled" % (tag.lower(), field), m_field(tag, field, "12,5mm")))
    out.append(("truncated", m_text(lambda s: s[:len(s) // 2])))
    out.append(("unclosed-tag", m_text(lambda s: s.replace("</Len>", "", 1))))
    out.append(("no-design", m_text(lambda s: re.sub(r"<DesignInformation>.*</DesignInformation>", "", s,
                                                       flags=re.S))))
    return out


def mutants():
    """Every mutant: (id, base, text)."""
    ref = reference_dir()
    for base in BASES:
        with open(os.path.join(ref, base), encoding="utf-8", errors="replace") as fp:
            src = fp.read()
        short = base[len("rocksim-"):-len(".rkt")]
        same = ET.tostring(ET.fromstring(src), encoding="unicode")  # the base as the mutants are written
        for mid, fn in mutations():
            if getattr(fn, "text_mutant", False):
                text = fn(src)
            else:
                root = fn(ET.fromstring(src))
                if root is None:
                    continue
                text = ET.tostring(root, encoding="unicode")
            if text == src or text == same:
                continue  # changes nothing (a mode set to the one it had)
            yield "%s.%s" % (short, mid), base, text


def generate(outdir):
    os.makedirs(outdir, exist_ok=True)
    ids = []
    for mid, base, text in mutants():
        with open(os.path.join(outdir, mid + ".rkt"), "w", encoding="utf-8") as fp:
            fp.write(text)
        ids.append((mid, base))
    return ids


# ---- OpenRocket's answers: the figures only ----

def figures_of(j):
    if "error" in j:
        return {"accepted": False, "error": j["error"]}
    comps = [{"depth": c["depth"], "type": c["type"], "name": c["name"], "x": c["x_abs_m"]}
             for c in j["components"]]
    return {"accepted": True, "length": j["length_m"], "mass": j["structure"]["mass_kg"],
            "cg": j["structure"]["cg_x_m"], "cp": j["aero"]["cp_x_m"], "cna": j["aero"]["cna"],
            "cd": j["aero"]["cd"], "components": comps, "load_warnings": len(j.get("load_warnings") or [])}


def compact(obj):
    """One JSON line, numbers to 10 significant digits (OpenRocket's last digits vary from run to run)."""
    def r(v):
        if isinstance(v, float):
            return float("%.10g" % v)
        if isinstance(v, dict):
            return {k: r(x) for k, x in v.items()}
        if isinstance(v, list):
            return [r(x) for x in v]
        return v
    return json.dumps(r(obj), sort_keys=True, separators=(",", ":"))


def ask_openrocket(datadir):
    home = os.environ.get("ORBENCH_HOME", "/work/oracle")
    rkt = os.path.join(ROOT, "..", "shared", "oracle", "openrocket", "rkt.sh")
    with tempfile.TemporaryDirectory() as tmp:
        ids = generate(tmp)
        files = [os.path.join(tmp, m + ".rkt") for m, _ in ids]
        r = subprocess.run([rkt] + files, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                           env=dict(os.environ, ORBENCH_HOME=home))
        got = {}
        for line in r.stdout.decode().splitlines():
            if line.startswith("{"):
                j = json.loads(line)
                got[j["file"][:-4]] = j
    commit = next((j.get("or_commit") for j in got.values() if j.get("or_commit")), None)
    os.makedirs(datadir, exist_ok=True)
    with open(os.path.join(datadir, "answers.jsonl"), "w") as fp:
        fp.write(json.dumps({"openrocket_commit": commit, "mutants": len(ids)}) + "\n")
        for mid, base in ids:
            ans = figures_of(got[mid]) if mid in got else {"accepted": False, "error": "no answer"}
            fp.write(compact(dict(id=mid, base=base, openrocket=ans)) + "\n")
    print("%d mutants, %d accepted by OpenRocket" % (len(ids), sum(1 for m, _ in ids if "error" not in got.get(m, {"error": 1}))))


# ---- ogive held to them ----

def same_name(ours, theirs):
    return ours == theirs.strip()


def compare(mid, o, g):
    """The disagreements of one mutant (a list of strings)."""
    if not o["accepted"]:
        return [] if not g["accepted"] else ["OpenRocket refuses it (%s), ogive imports it" % o["error"]]
    if not g["accepted"]:
        return ["OpenRocket imports it, ogive refuses it: %s" % g["error"]]
    if "mass" not in g:
        return ["ogive imports it but cannot measure it: %s" % g["error"]]
    bad = []
    oc, gc = o["components"], g["components"]
    if len(oc) != len(gc):
        bad.append("tree: %d components, OpenRocket %d" % (len(gc), len(oc)))
    else:
        for a, b in zip(gc, oc):
            if a["kind"] != b["type"] or a["depth"] != b["depth"] or not same_name(a["name"], b["name"]):
                bad.append("tree: %s '%s' at depth %d, OpenRocket %s '%s' at depth %d"
                           % (a["kind"], a["name"], a["depth"], b["type"], b["name"], b["depth"]))
                break
            if abs(a["x"] - b["x"]) > TOL["x"]:
                bad.append("tree: '%s' at %.5f m, OpenRocket %.5f m" % (b["name"], a["x"], b["x"]))
                break
    length = o["length"] or 1.0

    def rel(k, d):
        return abs(g[k] - num(k)) / abs(d) if d else abs(g[k] - num(k))
    def num(k):
        return o[k] if o[k] is not None else 0.0
    checks = [("mass", rel("mass", num("mass")) if num("mass") else abs(g["mass"])),
              ("cg", rel("cg", length) if num("mass") else 0.0),
              ("cp", rel("cp", length) if num("cna") else 0.0),
              ("cna", rel("cna", num("cna")) if num("cna") else abs(g["cna"])),
              ("cd", rel("cd", num("cd")))]
    for k, d in checks:
        if o[k] is None or (k in ("cg", "cp") and o["mass" if k == "cg" else "cna"] is None):
            continue  # OpenRocket gives no figure (NaN: a tube fin of no length makes its CNa 0/0)
        if not (d <= TOL[k]):
            bad.append("%s %.6g, OpenRocket %.6g (%.2f %%)" % (k, g[k], o[k], 100 * d))
    return bad


def check(figures_exe, datadir, report, drag):
    ans_path = os.path.join(datadir, "answers.jsonl")
    if not os.path.isdir(reference_dir()):
        print("skipped: ../shared/reference/rocksim is absent")
        return 77
    with open(ans_path) as fp:
        lines = [json.loads(x) for x in fp if x.strip()]
    answers = {a["id"]: a for a in lines[1:]}
    with tempfile.TemporaryDirectory() as tmp:
        ids = generate(tmp)
        if sorted(m for m, _ in ids) != sorted(answers):
            print("the mutants differ from those answered (tools/oracle-rkt.py ask-openrocket %s)" % datadir)
            return 1
        r = subprocess.run([figures_exe] + (["--drag-openrocket"] if drag == "openrocket" else []) +
                           [os.path.join(tmp, m + ".rkt") for m, _ in ids],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=600)
        if r.returncode not in (0, 1):
            print("%s crashed (exit %d): %s" % (figures_exe, r.returncode, r.stderr.decode(errors="replace")))
            return 1
        ours = {}
        for line in r.stdout.decode().splitlines():
            j = json.loads(line)
            ours[os.path.basename(j["file"])[:-4]] = j
    accepted = agree = known = 0
    failed = []
    used = set()
    for mid, _ in ids:
        o = answers[mid]["openrocket"]
        accepted += o["accepted"]
        bad = compare(mid, o, ours[mid])
        cause = next(((pat, why) for pat, why in KNOWN if fnmatch.fnmatchcase(mid, pat)), None)
        if not bad:
            agree += 1
        elif cause:
            known += 1
            used.add(cause[0])
            if report:
                print("known  %s: %s (%s)" % (mid, "; ".join(bad), cause[1]))
        else:
            failed.append("%s: %s" % (mid, "; ".join(bad)))
    for pat, why in KNOWN:
        if pat not in used and not why.startswith(FLOAT_ONLY):
            failed.append("%s: every such mutant agrees now, remove it from KNOWN" % pat)
    for f in failed:
        print("FAIL   " + f)
    both = sum(1 for m, _ in ids if answers[m]["openrocket"]["accepted"] and ours[m]["accepted"])
    print("%d mutants, %d accepted by OpenRocket, %d by both; ogive agrees on %d (%d known disagreements, "
          "%d failures)" % (len(ids), accepted, both, agree, known, len(failed)))
    return 1 if failed else 0


def main(argv):
    if len(argv) >= 3 and argv[1] == "generate":
        print("%d mutants" % len(generate(argv[2])))
        return 0
    if len(argv) >= 3 and argv[1] == "ask-openrocket":
        ask_openrocket(argv[2])
        return 0
    if len(argv) >= 4 and argv[1] == "check":
        return check(argv[2], argv[3], "--report" in argv, "spec" if "--drag-spec" in argv else "openrocket")
    sys.stderr.write(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
