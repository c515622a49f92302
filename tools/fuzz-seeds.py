#!/usr/bin/env python3
"""Builds extra fuzz seeds from ../shared/reference at run time, into a directory of the build.

    tools/fuzz-seeds.py TARGET OUT_DIR [SHARED_DIR]

TARGET is ork, rkt, motorfile or motordb (the design target's inputs are programs, not files: it has none). The
reference files are never copied into the source tree and nothing here is committed. The .ork seeds
are the reference designs cut down to what the reader reads (the stored time series and the decal
images dropped, one simulation kept per design, so each seed is a few KiB and libFuzzer's mutations
stay fast), each written in the three containers. The RockSim seeds are the .rkt files of
reference/rocksim without RockSim's own computed tables and simulation results. The motor seeds are a spread of small .eng and .rse
files. The motordb seeds (from the project's own motors/thrustcurve.ogm, not the reference) are groups
of its records. Prints how many seeds it wrote; writes nothing and says so when the reference folder is absent.
"""
import gzip
import io
import os
import re
import sys
import zipfile

ZIP_DATE = (2025, 1, 1, 0, 0, 0)


def strip_design(xml):
    """The design with its simulations' stored data removed and only the first simulation kept."""
    xml = re.sub(rb"<databranch\b.*?</databranch>", b"", xml, flags=re.S)
    first = xml.find(b"</simulation>")
    end = xml.find(b"</simulations>")
    if first >= 0 and end > first:
        xml = xml[:first + len(b"</simulation>")] + xml[end:]
    return xml


def gz(data):
    buf = io.BytesIO()
    with gzip.GzipFile(fileobj=buf, mode="wb", mtime=0, filename="") as f:
        f.write(data)
    return buf.getvalue()


def zipped(data):
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr(zipfile.ZipInfo("rocket.ork", ZIP_DATE), data, zipfile.ZIP_DEFLATED)
    return buf.getvalue()


def read_design(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:4] == b"PK\x03\x04":
        with zipfile.ZipFile(io.BytesIO(data)) as z:
            names = [n for n in z.namelist() if n.endswith(".ork")]
            return z.read("rocket.ork" if "rocket.ork" in names else names[0])
    if data[:2] == b"\x1f\x8b":
        return gzip.decompress(data)
    return data


def ork(shared, out):
    designs = os.path.join(shared, "reference", "designs")
    n = 0
    for name in sorted(os.listdir(designs)):
        if not name.endswith(".ork"):
            continue
        xml = strip_design(read_design(os.path.join(designs, name)))
        base = name[:-4]
        for suffix, data in ((".ork", xml), (".gz.ork", gz(xml)), (".zip.ork", zipped(xml))):
            with open(os.path.join(out, base + suffix), "wb") as f:
                f.write(data)
            n += 1
    return n


def rkt(shared, out):
    d = os.path.join(shared, "reference", "rocksim")
    n = 0
    for name in sorted(os.listdir(d)):
        if not name.endswith(".rkt"):
            continue
        with open(os.path.join(d, name), "rb") as f:
            xml = f.read()
        # RockSim's results and curves are not read: cut, so that mutations reach the design
        xml = re.sub(rb"<SimulationResultsList>.*?</SimulationResultsList>", b"", xml, flags=re.S)
        xml = re.sub(rb"<(Cd|Cb|CNa|CP)(3|32|321)>.*?</\1\2>", b"", xml, flags=re.S)
        with open(os.path.join(out, name), "wb") as f:
            f.write(xml)
        n += 1
    return n


def motorfile(shared, out, every=25, max_bytes=12000):
    n = 0
    for sub in ("thrustcurve-2010", "thrustcurve-2015"):
        d = os.path.join(shared, "reference", "motors", sub)
        files = sorted(f for f in os.listdir(d) if f.endswith((".eng", ".rse")))
        for i, name in enumerate(files):
            path = os.path.join(d, name)
            if i % every or os.path.getsize(path) > max_bytes:
                continue
            with open(path, "rb") as f, open(os.path.join(out, sub + "-" + name), "wb") as g:
                g.write(f.read())
            n += 1
    return n


def motordb(root, out, every=40, group=3):
    """Groups of records of the shipped database (the project's own motors/thrustcurve.ogm), as
    tests/fuzz/fuzz_motordb.c takes them: records only, the target writes the header."""
    path = os.path.join(root, "motors", "thrustcurve.ogm")
    if not os.path.exists(path):
        return 0
    records = [l for l in open(path, encoding="utf-8").read().split("\n") if l and not l.startswith("#")]
    n = 0
    for i in range(0, len(records), every):
        with open(os.path.join(out, "shipped-%04d" % i), "w", encoding="utf-8") as f:
            f.write("\n".join(records[i:i + group]) + "\n")
        n += 1
    return n


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    target, out = sys.argv[1], sys.argv[2]
    shared = sys.argv[3] if len(sys.argv) > 3 else os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                               "..", "..", "shared")
    if target == "motordb":
        os.makedirs(out, exist_ok=True)
        root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
        print("fuzz-seeds: %d motordb seeds from motors/thrustcurve.ogm in %s" % (motordb(root, out), out))
        return
    if not os.path.isdir(os.path.join(shared, "reference")):
        print("fuzz-seeds: %s/reference is absent: no extra seeds" % shared)
        return
    os.makedirs(out, exist_ok=True)
    if target == "ork":
        n = ork(shared, out)
    elif target == "rkt":
        n = rkt(shared, out)
    elif target == "motorfile":
        n = motorfile(shared, out)
    else:
        n = 0
    print("fuzz-seeds: %d %s seeds from %s/reference in %s" % (n, target, shared, out))


if __name__ == "__main__":
    main()
