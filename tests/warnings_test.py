#!/usr/bin/env python3
"""The flight warnings of `ogive sim --json` against those OpenRocket stored with each simulation of
the reference designs (../shared/reference/designs: <warning> elements of its <flightdata>), by kind:
high-speed deployment and supersonic flight, where OpenRocket raises them (docs/warnings.md). Each
kind must be raised by ogive on a flight where OpenRocket stored it, and not where OpenRocket did not,
but for the flights listed in EXCUSED with the reason. Skips (77) without the reference data.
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
    return 1 if bad or compared < 20 else 0


sys.exit(main())
