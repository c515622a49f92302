#!/usr/bin/env python3
"""The flight and design warnings of `ogive sim --json` against those OpenRocket 24 stored with its
simulations (<warning> elements of its <flightdata>) in the reference designs and the wild corpus's
OpenRocket 24 files, by kind (OR_KIND: high-speed deployment, supersonic, large angle of attack, event
after landing, open airframe, discontinuity, gap, overlap, thick, jagged, zero-volume): each kind must
be raised by ogive on a flight where OpenRocket stored it, and not where OpenRocket did not, but for
the flights in EXCUSED with the reason (docs/warnings.md). Also: `ogive aero`'s CG against
OpenRocket's at ignition (check_aero_cg). Skips (77) without the reference data.
usage: warnings_test.py OGIVE SOURCE_DIR"""
import gzip, json, os, re, subprocess, sys, zipfile

OR_KIND = {"HighSpeedDeployment": "deploy_high_speed",
           "Body calculations may not be entirely accurate at supersonic speeds.": "supersonic",
           "Open forward airframe (diameter &gt; 0)": "open_airframe_forward",
           "Discontinuity in rocket body diameter": "diameter_discontinuity",
           "Gap in rocket airframe": "airframe_gap",
           "Overlap in airframe components": "airframe_overlap",
           "Thick fins may not simulate accurately": "thick_fin",
           "Jagged-edged fin predictions may be inaccurate": "jagged_fin",
           "Zero-volume bodies may not simulate accurately": "zero_volume_body"}
# LargeAOA: OpenRocket stores it as its own type (none of the reference flights has it)
OR_KIND["LargeAOA"] = "large_aoa"
CHECKED = set(OR_KIND.values()) | {"event_after_landing"}
# (design, simulation number, kind): the reason ogive's flight and OpenRocket's differ there
EXCUSED = {
    ("or24-two-stage-high-power-rocket.ork", 1, "open_airframe_forward"):
        "OpenRocket warns of the booster's open front while the separated booster flies stably in 6 DOF; "
        "ogive's separated stages tumble in 3 DOF from the separation",
    ("or24-two-stage-high-power-rocket.ork", 2, "open_airframe_forward"):
        "the same booster",
    ("Advanced-Propulsion-Association__Rocket-Hazard-Zone-Analysis__test-cases__Team600_ORK_PR2.ork", 3,
     "open_airframe_forward"):
        "the same class: a separated booster ('Booster', stage 2), which flies since its motor is in "
        "OpenRocket's 2025 list",
}


def read_xml(path):
    data = open(path, "rb").read()
    if data[:2] == b"PK":
        with zipfile.ZipFile(path) as z:
            data = z.read(next(n for n in z.namelist() if n.endswith(".ork")))
    elif data[:2] == b"\x1f\x8b":
        data = gzip.decompress(data)
    return data.decode("utf-8", "replace")


def stored_warnings(path):
    """[(status, set of kinds, stored results)] per simulation, in order"""
    xml = read_xml(path)
    out = []
    for sim in re.findall(r"<simulation status=\"(\w+)\">(.*?)</simulation>", xml, re.S):
        kinds = set()
        for typ, body in re.findall(r"<warning type=\"(\w+)\">(.*?)</warning>", sim[1], re.S):
            m = re.search(r"<description>(.*?)</description>", body, re.S)
            d = m.group(1).strip() if m else ""
            if typ in OR_KIND:
                kinds.add(OR_KIND[typ])
            elif d in OR_KIND:
                kinds.add(OR_KIND[d])
            elif d.startswith("Flight Event occurred after landing"):
                kinds.add("event_after_landing")
        out.append((sim[0], kinds, "<flightdata" in sim[1]))
    return out


def aero_cg(ogive, path, extra):
    res = subprocess.run([ogive, "aero", path, "--json"] + extra, capture_output=True, text=True)
    return json.loads(res.stdout)["cg_m"]


def stored_cg_at_ignition(path):
    """OpenRocket's CG location at t = 0 of the first up-to-date simulation of the default configuration"""
    xml = read_xml(path)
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
    wild = os.path.join(ref, "..", "wild")
    paths = [os.path.join(ref, n) for n in sorted(os.listdir(ref)) if n.startswith("or24-")]
    if os.path.isdir(wild):
        paths += [os.path.join(wild, n) for n in sorted(os.listdir(wild)) if n.endswith(".ork")]
    for path in paths:
        name = os.path.basename(path)
        # OpenRocket 24 stores each flight's warnings as elements of their kinds; 23.09 stored them
        # for some flights and not others (a 34 m/s deployment without its warning), older versions
        # otherwise: only OpenRocket 24's flights are compared
        m = re.search(r'<openrocket [^>]*creator="OpenRocket (\d+)\.', read_xml(path))
        if not m or int(m.group(1)) < 24:
            continue
        stored = stored_warnings(path)
        res = subprocess.run([ogive, "sim", path, "--json"], capture_output=True, text=True)
        try:
            sims = json.loads(res.stdout)["simulations"]
        except (ValueError, KeyError):
            print("%s: ogive sim wrote no JSON (exit %d)" % (name, res.returncode))
            bad += 1
            continue
        for i, s in enumerate(sims):
            if i >= len(stored):
                break
            status, theirs, has = stored[i]
            # only OpenRocket 23 and later store their warnings: a flight with none stored at all
            # might be from an older version
            if status != "uptodate" or not has or "warnings" not in s or s.get("status") != "ok":
                continue
            mine = {w["kind"] for w in s["warnings"] + s.get("design_warnings", [])} & CHECKED
            compared += 1
            for kind in CHECKED:
                if (kind in mine) != (kind in theirs):
                    why = EXCUSED.get((name, i + 1, kind))
                    print("%-45.45s sim %d %-22s ogive %-3s OpenRocket %-3s %s" % (
                        name, i + 1, kind, "yes" if kind in mine else "no", "yes" if kind in theirs else "no",
                        "excused: " + why if why else "DIFFERS"))
                    bad += not why
    print("%d flights compared, %d differences not excused" % (compared, bad))
    cg_ok = check_aero_cg(ogive, ref)
    return 1 if bad or compared < 20 or not cg_ok else 0


sys.exit(main())
