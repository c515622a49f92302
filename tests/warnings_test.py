#!/usr/bin/env python3
"""The flight warnings of `ogive sim --json` against those OpenRocket stored with each simulation of
the reference designs (../shared/reference/designs: <warning> elements of its <flightdata>), by kind:
high-speed deployment and supersonic flight, where OpenRocket raises them (docs/warnings.md). Each
kind must be raised by ogive on a flight where OpenRocket stored it, and not where OpenRocket did not,
but for the flights listed in EXCUSED with the reason. Also: `ogive aero`'s CG against OpenRocket's at ignition (check_aero_cg). Skips (77) without the reference data.
usage: warnings_test.py OGIVE SOURCE_DIR"""
import json, os, re, subprocess, sys, zipfile

OR_KIND = {"HighSpeedDeployment": "deploy_high_speed",
           "Body calculations may not be entirely accurate at supersonic speeds.": "supersonic"}
# LargeAOA: OpenRocket stores it as its own type (none of the reference flights has it)
OR_KIND["LargeAOA"] = "large_aoa"
CHECKED = set(OR_KIND.values())
# (design, simulation number, kind): the reason ogive's flight and OpenRocket's differ there
EXCUSED = {}


def stored_warnings(path):
    """[(status, set of kinds)] per simulation, in order"""
    with zipfile.ZipFile(path) as z:
        xml = z.read(next(n for n in z.namelist() if n.endswith(".ork"))).decode("utf-8", "replace")
    out = []
    for sim in re.findall(r"<simulation status=\"(\w+)\">(.*?)</simulation>", xml, re.S):
        kinds = set()
        for typ, body in re.findall(r"<warning type=\"(\w+)\">(.*?)</warning>", sim[1], re.S):
            if typ in OR_KIND:
                kinds.add(OR_KIND[typ])
            else:
                m = re.search(r"<description>(.*?)</description>", body, re.S)
                if m and m.group(1).strip() in OR_KIND:
                    kinds.add(OR_KIND[m.group(1).strip()])
        out.append((sim[0], kinds, "<flightdata" in sim[1]))
    return out


def aero_cg(ogive, path, extra):
    res = subprocess.run([ogive, "aero", path, "--json"] + extra, capture_output=True, text=True)
    return json.loads(res.stdout)["cg_m"]


def stored_cg_at_ignition(path):
    """OpenRocket's CG location at t = 0 of the first up-to-date simulation of the default configuration"""
    with zipfile.ZipFile(path) as z:
        xml = z.read(next(n for n in z.namelist() if n.endswith(".ork"))).decode("utf-8", "replace")
    m = re.search(r'<motorconfiguration configid="([^"]+)" default="true"', xml)
    if not m:
        return None
    for sim in re.findall(r"<simulation status=\"uptodate\">(.*?)</simulation>", xml, re.S):
        if "<configid>%s</configid>" % m.group(1) not in sim:
            continue
        b = re.search(r'<databranch [^>]*types="([^"]+)"[^>]*>(.*?)</databranch>', sim, re.S)
        if not b:
            continue
        col = b.group(1).split(",").index("CG location")
        first = re.search(r"<datapoint>([^<]*)</datapoint>", b.group(2)).group(1).split(",")
        return float(first[col])
    return None


def check_aero_cg(ogive, ref):
    """ogive aero's default CG is the selected configuration's at ignition: OpenRocket's CG at t = 0 of
    a flight of that configuration, within 2.5 mm (observed 1.9 mm, the clustered-motors design; the file stores mm); the empty rocket's
    CG (--no-motors), the figure aero gave before, is checked to be further off than that"""
    bad = n = 0
    wrong_caught = 0
    for name in sorted(os.listdir(ref)):
        if not name.startswith("or24-"):
            continue
        path = os.path.join(ref, name)
        theirs = stored_cg_at_ignition(path)
        if theirs is None:
            continue
        mine, empty = aero_cg(ogive, path, []), aero_cg(ogive, path, ["--no-motors"])
        n += 1
        ok = abs(mine - theirs) <= 0.0025
        wrong_caught += abs(empty - theirs) > 0.0025
        print("aero CG %-45s ogive %.4f m, OpenRocket %.4f m, empty rocket %.4f m %s" % (
            name, mine, theirs, empty, "ok" if ok else "DIFFERS"))
        bad += not ok
    print("aero CG: %d designs, %d differ; the empty rocket's CG would fail %d" % (n, bad, wrong_caught))
    return bad == 0 and n >= 5 and wrong_caught == n


def main():
    ogive, src = sys.argv[1], sys.argv[2]
    ref = os.path.join(src, "..", "shared", "reference", "designs")
    if not os.path.isdir(ref):
        print("skipped: ../shared/reference/designs is absent")
        return 77
    bad = compared = 0
    for name in sorted(os.listdir(ref)):
        if not name.startswith("or24-"):
            continue
        stored = stored_warnings(os.path.join(ref, name))
        res = subprocess.run([ogive, "sim", os.path.join(ref, name), "--json"], capture_output=True, text=True)
        sims = json.loads(res.stdout)["simulations"]
        for i, s in enumerate(sims):
            status, theirs, has = stored[i]
            if status != "uptodate" or not has or "warnings" not in s:
                continue
            mine = {w["kind"] for w in s["warnings"]} & CHECKED
            compared += 1
            for kind in CHECKED:
                if (kind in mine) != (kind in theirs):
                    why = EXCUSED.get((name, i + 1, kind))
                    print("%-45s sim %d %-18s ogive %-3s OpenRocket %-3s %s" % (
                        name, i + 1, kind, "yes" if kind in mine else "no", "yes" if kind in theirs else "no",
                        "excused: " + why if why else "DIFFERS"))
                    bad += not why
    print("%d flights compared, %d differences not excused" % (compared, bad))
    cg_ok = check_aero_cg(ogive, ref)
    return 1 if bad or compared < 20 or not cg_ok else 0


sys.exit(main())
