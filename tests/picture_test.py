#!/usr/bin/env python3
"""The pictures (docs/pictures.md): ogive draw, draw --back, template, plot and dispersion --svg write
SVG 1.1 that parses, with the elements each picture must hold, sized in mm with a viewBox of the
same numbers; the templates' outlines measure what the design says (the .ork's own XML, read here,
not ogive's reading of it) within 0.01 mm; with --browser, each picture is opened in headless
Chromium and its screenshot must not be blank.

usage: picture_test.py OGIVE BUNDLED.ork REFERENCE_DIR OUT_DIR [--browser] [--quick]
(--quick: the bundled design and one reference design only, for the builds that repeat the test)
Exit 77 (skipped, saying why) with --browser when chromium is absent, once the checks of structure
have passed (their failure is exit 1 all the same); without the reference designs only the bundled
design is drawn and measured.
"""
import math
import os
import re
import shutil
import struct
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile
import zlib

SVG = "{http://www.w3.org/2000/svg}"
TOL_MM = 0.01  # the writer prints 3 decimals (1 um); the check leaves ten times that

failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL: " + msg)


def run(ogive, *args):
    p = subprocess.run([ogive] + list(args), capture_output=True, text=True, timeout=240)
    if p.returncode != 0:
        fail("ogive %s exited %d: %s" % (" ".join(args), p.returncode, p.stderr.strip()))
    return p


def parse(path):
    """The SVG's root, after checking the mm size against the viewBox."""
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as e:
        fail("%s does not parse: %s" % (path, e))
        return None
    if root.tag != SVG + "svg" or root.get("version") != "1.1":
        fail("%s: root is not <svg version=1.1>" % path)
    w, h = root.get("width", ""), root.get("height", "")
    m = re.fullmatch(r"([0-9.]+)mm", w), re.fullmatch(r"([0-9.]+)mm", h)
    vb = (root.get("viewBox") or "").split()
    if not m[0] or not m[1] or len(vb) != 4:
        fail("%s: width/height not in mm or no viewBox (%s, %s, %s)" % (path, w, h, vb))
        return root
    if [float(v) for v in vb] != [0.0, 0.0, float(m[0].group(1)), float(m[1].group(1))]:
        fail("%s: viewBox %s is not 0 0 WIDTH HEIGHT in mm" % (path, vb))
    return root


def title(el):
    t = el.find(SVG + "title")
    return t.text if t is not None else None


def cls(el):
    return (el.get("class") or "").split()


def points(el):
    return [tuple(float(v) for v in p.split(",")) for p in el.get("points").split()]


def need(path, root, what, count_min, pred):
    n = sum(1 for el in root.iter() if pred(el))
    if n < count_min:
        fail("%s: %d %s, expected at least %d" % (path, n, what, count_min))
    return n


def by_id(root, ident):
    for el in root.iter():
        if el.get("id") == ident:
            return el
    return None


# ==== the design's own numbers, from its XML ========================================================

def ork_xml(path):
    with open(path, "rb") as f:
        head = f.read(4)
    if head[:2] == b"PK":
        with zipfile.ZipFile(path) as z:
            return ET.fromstring(z.read("rocket.ork"))
    if head[:2] == b"\x1f\x8b":
        import gzip
        with gzip.open(path) as f:
            return ET.fromstring(f.read())
    return ET.parse(path).getroot()


def num(el, tag):
    t = el.find(tag)
    if t is None or t.text is None:
        return None
    try:
        return float(t.text)
    except ValueError:
        return None  # "auto"


def expected_parts(ork):
    """{name: [(kind, width_mm, height_mm)]} for the fin sets; {name: [od_mm]} for rings and bulkheads
    whose outer diameter the file gives (or whose parent tube's inner diameter gives it)."""
    fins, rings = {}, {}
    root = ork_xml(ork)
    parent = {c: p for p in root.iter() for c in p}
    for el in root.iter():
        tab = (num(el, "tabheight") or 0.0) if el.find("tablength") is not None and (num(el, "tablength") or 0) > 0 else 0.0
        name = el.findtext("name")
        if el.tag == "trapezoidfinset":
            root_c, tip, h, sweep = num(el, "rootchord"), num(el, "tipchord"), num(el, "height"), num(el, "sweeplength")
            w = max(root_c, sweep + tip) - min(0.0, sweep)
            fins.setdefault(name, []).append(("trapezoid", 1000 * w, 1000 * (h + tab)))
        elif el.tag == "ellipticalfinset":
            fins.setdefault(name, []).append(("elliptical", 1000 * num(el, "rootchord"), 1000 * (num(el, "height") + tab)))
        elif el.tag == "freeformfinset":
            pts = [(float(p.get("x")), float(p.get("y"))) for p in el.find("finpoints")]
            xs, ys = [p[0] for p in pts], [p[1] for p in pts]
            low = min(min(ys), -tab)
            fins.setdefault(name, []).append(("free-form", 1000 * (max(xs) - min(xs)), 1000 * (max(ys) - low)))
        elif el.tag in ("centeringring", "bulkhead"):
            r = num(el, "outerradius")
            if r is None:
                # auto: the inner radius of the tube it sits in
                tube = parent.get(parent.get(el))
                if tube is not None and tube.tag in ("bodytube", "innertube", "tubecoupler"):
                    outer = num(tube, "radius") if tube.tag == "bodytube" else num(tube, "outerradius")
                    thick = num(tube, "thickness")
                    if outer is not None and thick is not None:
                        r = outer - thick
            if r is not None:
                rings.setdefault(name, []).append(2000 * r)
    return fins, rings


# ==== the pictures ===================================================================================

def check_side(path):
    root = parse(path)
    if root is None:
        return
    need(path, root, "body outlines", 2, lambda e: e.tag == SVG + "polygon" and "body" in cls(e))
    need(path, root, "CG marks", 1, lambda e: e.tag == SVG + "circle" and "cg" in cls(e))
    need(path, root, "CP marks", 1, lambda e: e.tag == SVG + "circle" and "cp" in cls(e))
    for ident in ("title-block", "dimensions", "cg-cp"):
        if by_id(root, ident) is None:
            fail("%s: no <g id=%s>" % (path, ident))
    text = " ".join(t.text or "" for t in root.iter(SVG + "text"))
    if "stability margin" not in text or "cal" not in text:
        fail("%s: the title block does not give the stability margin" % path)
    return root


def check_back(path):
    root = parse(path)
    if root is None:
        return
    need(path, root, "body circles", 1, lambda e: e.tag == SVG + "circle" and "body" in cls(e))
    return root


def check_templates(path, pages, ork, paper_mm):
    fins, rings = expected_parts(ork) if ork else ({}, {})
    got_fins, got_rings = {}, {}
    for p in pages:
        root = parse(p)
        if root is None:
            continue
        w, h = float(root.get("width")[:-2]), float(root.get("height")[:-2])
        if (w, h) != paper_mm:
            fail("%s: page is %g x %g mm, not %g x %g" % (p, w, h, paper_mm[0], paper_mm[1]))
        for ident, length in (("ruler-mm", 100.0), ("ruler-in", 101.6)):
            g = by_id(root, ident)
            base = [e for e in g.iter(SVG + "line") if "ruler-base" in cls(e)] if g is not None else []
            if len(base) != 1 or abs(float(base[0].get("x2")) - float(base[0].get("x1")) - length) > TOL_MM:
                fail("%s: %s is not %g mm long" % (p, ident, length))
        for e in root.iter(SVG + "polygon"):
            if "fin" in cls(e) and "cut" in cls(e):
                pts = points(e)
                xs, ys = [q[0] for q in pts], [q[1] for q in pts]
                got_fins.setdefault(title(e), []).append((max(xs) - min(xs), max(ys) - min(ys)))
                if min(xs) < 0 or max(xs) > w or min(ys) < 0 or max(ys) > h:
                    fail("%s: fin %s leaves the page" % (p, title(e)))
        for e in root.iter(SVG + "circle"):
            if "ring-outer" in cls(e):
                got_rings.setdefault(title(e), []).append(2 * float(e.get("r")))
        for e in root.iter(SVG + "rect"):
            if "guide" in cls(e):
                got_rings.setdefault("guide:" + title(e), []).append(float(e.get("width")))
    checked = 0
    for name, want in fins.items():
        have = sorted(got_fins.get(name, []))
        want_s = sorted((wd, ht) for _, wd, ht in want)
        if len(have) != len(want_s):
            fail("%s: fin set %s drawn %d times, the design has %d" % (path, name, len(have), len(want_s)))
            continue
        for (hw, hh), (ww, wh), kind in zip(have, want_s, [k for k, _, _ in want]):
            if abs(hw - ww) > TOL_MM or abs(hh - wh) > TOL_MM:
                fail("%s: fin set %s is %.3f x %.3f mm on paper, the design says %.3f x %.3f" % (path, name, hw, hh, ww, wh))
            checked += 1
    for name, want in rings.items():
        have = sorted(got_rings.get(name, []))
        for od in want:
            if not any(abs(od - x) <= TOL_MM for x in have):
                fail("%s: ring %s: no outline of %.3f mm (drawn: %s)" % (path, name, od, have))
            checked += 1
    return checked


def check_plot(path, stored):
    root = parse(path)
    if root is None:
        return
    lines = [e for e in root.iter(SVG + "polyline") if "line" in cls(e)]
    if not any("ogive" in (title(e) or "") for e in lines):
        fail("%s: no line of ogive's flight" % path)
    if stored and not any("OpenRocket" in (title(e) or "") for e in lines):
        fail("%s: OpenRocket's stored series is not overlaid" % path)
    ev = by_id(root, "events")
    names = [title(e) or "" for e in ev.iter(SVG + "line")] if ev is not None else []
    for want in ("apogee", "burnout"):
        if not any(want in n for n in names):
            fail("%s: no %s event marked (events: %s)" % (path, want, names))


def check_map(path, landed):
    root = parse(path)
    if root is None:
        return
    g = by_id(root, "landings")
    n = len(list(g.iter(SVG + "circle"))) if g is not None else 0
    if n != landed:
        fail("%s: %d landing points, the run landed %d" % (path, n, landed))
    e = by_id(root, "ellipses")
    if e is None or len(list(e.iter(SVG + "polygon"))) != 3:
        fail("%s: not three sigma ellipses" % path)
    for ident in ("site", "scale-bar", "north-arrow"):
        if by_id(root, ident) is None:
            fail("%s: no %s" % (path, ident))


# ==== the browser ====================================================================================

def png_pixels(path):
    """(width, height, rows of RGB(A) bytes) of an 8-bit RGB or RGBA PNG (Chromium's screenshots)."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG")
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
            if depth != 8 or ctype not in (2, 6):
                raise ValueError("PNG colour type %d depth %d" % (ctype, depth))
            bpp = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride, rows, prev = w * bpp, [], bytearray(w * bpp)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return w, h, bpp, rows


CELL_W, CELL_H, COLUMNS = 240, 170, 6


def screenshots(chromium, svgs, out):
    """One headless Chromium run: a page showing every picture in a cell of its own (as <img>, so each
    is rendered by the browser's SVG engine as a person opening it sees it), one screenshot; then each
    cell must hold a drawing (not blank, not one colour, not Chromium's small broken-image icon)."""
    page = os.path.join(out, "pictures.html")
    rows = (len(svgs) + COLUMNS - 1) // COLUMNS
    with open(page, "w") as f:
        f.write("<!DOCTYPE html><html><body style='margin:0;background:#fff'>")
        for i, svg in enumerate(svgs):
            x, y = (i % COLUMNS) * CELL_W, (i // COLUMNS) * CELL_H
            f.write("<img src='file://%s' style='position:absolute;left:%dpx;top:%dpx;width:%dpx;height:%dpx;"
                    "object-fit:contain'>" % (os.path.abspath(svg), x + 2, y + 2, CELL_W - 4, CELL_H - 4))
        f.write("</body></html>")
    png = os.path.join(out, "pictures.png")
    if os.path.exists(png):
        os.remove(png)
    subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
                    "--allow-file-access-from-files", "--window-size=%d,%d" % (COLUMNS * CELL_W, rows * CELL_H),
                    "--screenshot=" + png, "file://" + os.path.abspath(page)], capture_output=True, timeout=180)
    if not os.path.exists(png):
        fail("chromium wrote no screenshot of %s" % page)
        return
    w, h, bpp, pix = png_pixels(png)
    print("  %s: %dx%d px, %d pictures" % (png, w, h, len(svgs)))
    for i, svg in enumerate(svgs):
        x0, y0 = (i % COLUMNS) * CELL_W, (i // COLUMNS) * CELL_H
        ink, colours, total = 0, set(), 0
        for y in range(y0 + 2, min(y0 + CELL_H - 2, h)):
            r = pix[y]
            for x in range(x0 + 2, min(x0 + CELL_W - 2, w)):
                px = r[x * bpp:x * bpp + 3]
                total += 1
                if px != b"\xff\xff\xff":
                    ink += 1
                    colours.add(px)
        share = ink / float(total or 1)
        print("    %s: %.2f %% drawn, %d colours" % (os.path.basename(svg), 100 * share, len(colours)))
        # a drawing inks a few percent of its cell in many shades (antialiasing); blank, one colour or
        # the broken-image icon (a few hundred pixels) fails
        if share < 0.01 or share > 0.95 or len(colours) < 8:
            fail("%s: the screenshot looks blank (%.2f %% drawn, %d colours)" % (svg, 100 * share, len(colours)))


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    browser = "--browser" in sys.argv
    quick = "--quick" in sys.argv
    ogive, bundled, refdir, out = args[:4]
    os.makedirs(out, exist_ok=True)
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    designs = [("bundled", bundled, True)]
    # every picture of three designs (pods, a cluster and elliptical fins, free-form fins); the
    # templates of two more whose fins have tabs (a high-power rocket's guides split over pieces)
    for name, full in (("or24-pods--powered-with-recovery-deployment", True), ("or24-clustered-motors", True),
                       ("v1-three-stage-rocket", True), ("or24-dual-parachute-deployment", False),
                       ("or24-two-stage-high-power-rocket", False)):
        p = os.path.join(refdir, name + ".ork")
        if os.path.exists(p) and (not quick or name.startswith("or24-pods")):
            designs.append((name, p, full))
    if len(designs) == 1:
        print("note: %s is absent: only the bundled design is drawn and measured" % refdir)
    pictures = []  # (svg, size in mm)
    measured = 0
    for tag, ork, full in designs:
        base = os.path.join(out, tag)
        for paper, size in (("a4", (210.0, 297.0)), ("letter", (215.9, 279.4))):
            p = run(ogive, "template", ork, "--paper", paper, "--out", base + "-fins-" + paper + ".svg")
            pages = [l.strip() for l in p.stdout.splitlines()[1:] if l.strip().endswith(".svg")]
            if not pages:
                fail("%s: ogive template listed no pages" % ork)
                continue
            measured += check_templates(base, pages, ork, size)
            if paper == "a4" and full:
                pictures += pages
        if not full:
            continue
        run(ogive, "draw", ork, "--out", base + "-side.svg")
        pictures.append(base + "-side.svg")
        check_side(base + "-side.svg")
        run(ogive, "draw", ork, "--back", "--out", base + "-back.svg")
        pictures.append(base + "-back.svg")
        check_back(base + "-back.svg")
        stored = tag != "bundled"
        run(ogive, "plot", ork, "--sim", "1", "--out", base + "-plot.svg")
        check_plot(base + "-plot.svg", stored)
        pictures.append(base + "-plot.svg")
        p = run(ogive, "dispersion", ork, "--sim", "1", "-n", "60", "--threads", "2", "--svg", base + "-map.svg",
                "--json")
        try:
            import json
            landed = json.loads(p.stdout)["flew"]
        except (ValueError, KeyError):
            landed = -1
        check_map(base + "-map.svg", landed)
        pictures.append(base + "-map.svg")
    print("%d pictures written and parsed; %d template outlines measured against the designs' XML" %
          (len(pictures), measured))
    if measured == 0:
        fail("no template outline was measured")
    if browser and chromium:
        screenshots(chromium, pictures, out)
    # bad input: a usage error is exit 2, a design with nothing to cut is a failure naming it
    for bad in (["draw"], ["template", bundled, "--paper", "a3"], ["plot", bundled], ["plot", bundled, "--sim", "1", "--y", "nope"],
                ["draw", bundled, "--config", "99"]):
        p = subprocess.run([ogive] + bad, capture_output=True, text=True)
        if p.returncode != 2:
            fail("ogive %s: exit %d, not 2 (usage)" % (" ".join(bad), p.returncode))
    if failures:
        return 1
    if browser and not chromium:
        # the structure was checked and holds; the browser's part could not be done
        print("skipped: chromium is not installed (tools/deps.sh installs Debian's chromium package): "
              "the pictures parse and measure right, but were not opened in a browser")
        return 77
    return 0


if __name__ == "__main__":
    sys.exit(main())
