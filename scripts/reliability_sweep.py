#!/usr/bin/env python3
"""Reliability sweep: `geotext emboss` at many random placements, every output judged by the
independent checker (tests/tools/check_solid.cpp, CGAL only).

Each placement, reproducible from (--seed, its index): a mesh (round robin over the list), a
random front-facing spot (a random view direction, an area-weighted random face whose unit
normal has a dot product > 0.3 with it, its centroid), a placement curve of three points on
the surface (the straightest geodesic from the spot along a random tangent, half of a span of
15-35 % of the bounding-box diagonal each way, `geotext geodesic trace`), a random word,
`--fit` with the em size `geotext layout --fit --report` chooses, static or dynamic mapping,
and a signed offset drawn from --offset-range times that size (or 0 for an imprint).

Each emboss ends in one class: valid, refused (exit 1, nothing written), invalid_warned /
invalid_silent (exit 0 but the file is not a valid closed solid; warned when the report or
stderr speaks of an intersection, or, for a file that is only open, says the output is open), left_file (exit 1 but a file was left), no_output (exit 0
without the file), crash (a signal, a sanitizer report or another exit code), hang (timeout).
Input meshes that are not valid solids themselves are tallied apart: the headline is the share
of valid closed solids over placements on valid-solid inputs.

Exit status: 0 pass; 1 when a placement crashed, hung, left a file or exited 0 without one,
when an input that is a valid solid gave an invalid file with exit 0 (with
--allow-intersections among the emboss arguments: one written without a warning), or when the
valid share is below --min-valid; 2 on a usage or set-up error; 77 when numpy is missing.

  reliability_sweep.py [--meshes M.ply ...] [--shapes sphere,torus,...|none] [--max-faces N]
      [--count N] [--seed S] [--jobs J] [--geotext PATH] [--checker PATH] [--out-dir DIR]
      [--imprint-fraction F] [--offset-range LO,HI] [--min-valid X] [--timeout SECONDS]
      [--json SUMMARY.json] [-- EXTRA emboss arguments]

The extra arguments go to `geotext emboss` only (e.g. --allow-intersections, --normal-mode
average); the size comes from `geotext layout` with the default font and spacing.
"""
import argparse
import collections
import concurrent.futures
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

try:
    import numpy as np
except ImportError:
    print("reliability_sweep.py needs numpy (Debian python3-numpy, see scripts/install-deps.sh)",
          file=sys.stderr)
    sys.exit(77)

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# The scanned test meshes: $GEOTEXT_TEST_MESHES, else ../shared/meshes beside the checkout.
TEST_MESHES = (os.environ.get("GEOTEXT_TEST_MESHES") or
               os.path.join(os.path.dirname(REPO), "shared", "meshes"))

# Procedural inputs (`geotext make-mesh`, docs/CLI.md): name -> make-mesh arguments.
SHAPES = {
    "sphere": ["sphere", "--subdivisions", "4"],
    "noisy_sphere": ["sphere", "--subdivisions", "4", "--noise", "0.06,3", "--noise-seed", "3"],
    "cylinder": ["cylinder", "--segments", "48", "--rings", "16", "--cap-rings", "4"],
    "torus": ["torus", "--major", "1", "--minor", "0.4", "--major-segments", "64",
              "--minor-segments", "32"],
    "cone": ["cone", "--segments", "32", "--rings", "12", "--cap-rings", "4", "--height", "1.5"],
    "box": ["box", "--size", "2,1.5,1", "--subdivisions", "12"],
}

WORDS = ["Bunny", "Stone", "Amber", "quartz", "Lion", "Dragon", "Pepper", "Atlas", "Nova",
         "Ember", "Kilo", "Zephyr", "Harbor", "Willow", "Maple", "Orbit", "Copper", "Vertex",
         "delta", "Echo", "Falcon", "Garden", "Indigo", "Jasper", "Lumen", "Marble", "Relief",
         "Summit", "Tulip", "Velvet", "Wander", "Yellow", "Basalt", "Canyon", "Meadow", "Pixel",
         "Sketch", "Timber", "Granite", "Horizon", "Lantern", "Mosaic", "Nimbus", "Saffron",
         "Mesh3D", "R2D2", "Area51", "Fox", "Owl", "Sun", "Sea", "Oak", "Elm", "Ivy", "Cobalt"]

CLASSES = ["valid", "refused", "invalid_warned", "invalid_silent", "left_file", "no_output",
           "crash", "hang", "unplaced"]
HEADERS = ["valid", "refused", "inv.warn", "inv.silent", "left file", "no output", "crash",
           "hang", "unplaced"]
SANITIZER = re.compile(r"ERROR: (Address|Leak|Memory|Thread)Sanitizer|runtime error:")
PLY_TYPES = {"char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2",
             "int16": "i2", "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4",
             "uint": "u4", "uint32": "u4", "float": "f4", "float32": "f4", "double": "f8",
             "float64": "f8"}


# ---------------------------------------------------------------------------------------------
# Mesh reading (for drawing placements only; geotext and the checker read the files themselves)

def fan(polygons):
    return [(p[0], p[k], p[k + 1]) for p in polygons for k in range(1, len(p) - 1)]


def read_ply(path):
    with open(path, "rb") as f:
        data = f.read()
    end = data.find(b"end_header")
    if not data.startswith(b"ply") or end < 0:
        raise ValueError("not a PLY file")
    body = data.index(b"\n", end) + 1
    fmt, elements = None, []
    for line in data[:end].decode("ascii", "replace").splitlines():
        w = line.split()
        if not w:
            continue
        if w[0] == "format":
            fmt = w[1]
        elif w[0] == "element":
            elements.append((w[1], int(w[2]), []))
        elif w[0] == "property":
            elements[-1][2].append((w[-1], w[1:-1]))
    if fmt == "ascii":
        tokens = data[body:].split()
        pos, out = 0, {}
        for name, count, props in elements:
            rows = []
            for _ in range(count):
                row = {}
                for pname, ptype in props:
                    if ptype[0] == "list":
                        n = int(tokens[pos])
                        row[pname] = [int(t) for t in tokens[pos + 1:pos + 1 + n]]
                        pos += 1 + n
                    else:
                        row[pname] = float(tokens[pos])
                        pos += 1
                rows.append(row)
            out[name] = rows
        verts = np.array([[r["x"], r["y"], r["z"]] for r in out["vertex"]], dtype=float)
        key = next(p for p, t in elements[[e[0] for e in elements].index("face")][2]
                   if t[0] == "list")
        faces = fan([r[key] for r in out["face"]])
        return verts, np.array(faces, dtype=np.int64).reshape(-1, 3)
    order = "<" if fmt == "binary_little_endian" else ">"
    pos, verts, faces = body, None, None
    for name, count, props in elements:
        lists = [p for p in props if p[1][0] == "list"]
        if not lists:
            dt = np.dtype([(p, order + PLY_TYPES[t[0]]) for p, t in props])
            arr = np.frombuffer(data, dt, count, pos)
            pos += dt.itemsize * count
            if name == "vertex":
                verts = np.stack([arr["x"], arr["y"], arr["z"]], axis=1).astype(float)
            continue
        # Fast path: every list holds 3 entries (a triangle mesh); checked below.
        fields = []
        for p, t in props:
            if t[0] == "list":
                fields += [(p + "_n", order + PLY_TYPES[t[1]]), (p, order + PLY_TYPES[t[2]], (3,))]
            else:
                fields.append((p, order + PLY_TYPES[t[0]]))
        dt = np.dtype(fields)
        arr = np.frombuffer(data, dt, count, pos) if pos + dt.itemsize * count <= len(data) else None
        if arr is None or any((arr[p + "_n"] != 3).any() for p, _ in lists):
            raise ValueError("only triangle PLY files are read here (element %s)" % name)
        pos += dt.itemsize * count
        if name == "face":
            faces = arr[lists[0][0]].astype(np.int64)
    if verts is None or faces is None:
        raise ValueError("no vertex or face element")
    return verts, faces


def read_off(path):
    words = []
    with open(path) as f:
        for line in f:
            words += line.split("#", 1)[0].split()
    if not words or not words[0].endswith("OFF"):
        raise ValueError("not an OFF file")
    nv, nf = int(words[1]), int(words[2])
    pos = 4
    verts = np.array(words[pos:pos + 3 * nv], dtype=float).reshape(nv, 3)
    pos += 3 * nv
    polygons = []
    for _ in range(nf):
        n = int(words[pos])
        polygons.append([int(w) for w in words[pos + 1:pos + 1 + n]])
        pos += 1 + n
    return verts, np.array(fan(polygons), dtype=np.int64).reshape(-1, 3)


def read_obj(path):
    verts, polygons = [], []
    with open(path) as f:
        for line in f:
            w = line.split()
            if w and w[0] == "v":
                verts.append([float(x) for x in w[1:4]])
            elif w and w[0] == "f":
                idx = [int(t.split("/")[0]) for t in w[1:]]
                polygons.append([i - 1 if i > 0 else len(verts) + i for i in idx])
    return np.array(verts, dtype=float), np.array(fan(polygons), dtype=np.int64).reshape(-1, 3)


class Surface:
    """Face areas, unit normals and centroids of a triangle mesh, for drawing spots."""

    def __init__(self, name, path):
        ext = os.path.splitext(path)[1].lower()
        reader = {".ply": read_ply, ".off": read_off, ".obj": read_obj}.get(ext)
        if reader is None:
            raise ValueError("%s: the sweep reads .ply, .off and .obj meshes" % path)
        v, f = reader(path)
        if len(f) == 0 or f.min() < 0 or f.max() >= len(v):
            raise ValueError("%s: no faces or a vertex index out of range" % path)
        self.name, self.path = name, path
        p0, p1, p2 = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
        cross = np.cross(p1 - p0, p2 - p0)
        length = np.linalg.norm(cross, axis=1)
        self.area = 0.5 * length
        self.normal = cross / np.maximum(length, 1e-300)[:, None]
        self.centroid = (p0 + p1 + p2) / 3.0
        self.diagonal = float(np.linalg.norm(v.max(axis=0) - v.min(axis=0)))
        self.faces = len(f)
        self.input = None  # the checker's verdict on the mesh itself


# ---------------------------------------------------------------------------------------------
# Running the tools

def run(cmd, timeout):
    start = time.monotonic()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, errors="replace", timeout=timeout,
                           stdin=subprocess.DEVNULL)
        return p.returncode, p.stdout, p.stderr, time.monotonic() - start, False
    except subprocess.TimeoutExpired as e:
        out = e.stdout.decode(errors="replace") if isinstance(e.stdout, bytes) else (e.stdout or "")
        err = e.stderr.decode(errors="replace") if isinstance(e.stderr, bytes) else (e.stderr or "")
        return None, out, err, time.monotonic() - start, True


def fmt_vec(v):
    return ",".join("%.17g" % x for x in v)


def first_line(text):
    for line in text.splitlines():
        if line.strip() and not line.startswith("warning:"):
            return line.strip()
    return text.strip().splitlines()[0] if text.strip() else ""


def check_mesh(checker, path, timeout):
    rc, out, err, _, timed_out = run([checker, "--pairs", path], timeout)
    verdict = {"exit": rc, "error": first_line(err) if rc == 2 else None}
    if timed_out:
        verdict["error"] = "the checker timed out"
    try:
        verdict.update(json.loads(out.splitlines()[0]))
    except (ValueError, IndexError):
        pass
    verdict["valid"] = rc == 0
    return verdict


def trace(args, surface, start, direction, length):
    cmd = [args.geotext, "geodesic", "trace", "--mesh", surface.path, "--from", fmt_vec(start),
           "--dir", fmt_vec(direction), "--length", "%.17g" % length, "--json"]
    rc, out, _, _, _ = run(cmd, args.timeout)
    try:
        t = json.loads(out) if rc == 0 else None
    except ValueError:
        t = None
    if t is None:
        return None
    if t["hit_boundary"] or t["hit_step_limit"] or t["length_traced"] < 0.999 * length:
        return None  # stopped at a boundary or came back short
    return np.array(t["end"]["xyz"], dtype=float)


def draw_curve(args, rng, surface):
    """Three surface points through a random front-facing spot, or None after 100 draws."""
    for _ in range(100):
        view = rng.normal(size=3)
        view /= np.linalg.norm(view)
        weight = surface.area * (surface.normal @ view > 0.3)
        cdf = np.cumsum(weight)
        if cdf[-1] <= 0:
            continue
        face = min(int(np.searchsorted(cdf, rng.random() * cdf[-1], side="right")), surface.faces - 1)
        n, spot = surface.normal[face], surface.centroid[face]
        tangent = rng.normal(size=3)
        tangent -= (tangent @ n) * n
        if np.linalg.norm(tangent) < 1e-9:
            continue
        tangent /= np.linalg.norm(tangent)
        span = rng.uniform(0.15, 0.35) * surface.diagonal
        ahead = trace(args, surface, spot, tangent, span / 2)
        behind = trace(args, surface, spot, -tangent, span / 2) if ahead is not None else None
        if behind is None:
            continue
        points = [behind, spot, ahead]
        if min(np.linalg.norm(points[i] - points[j]) for i, j in ((0, 1), (1, 2), (0, 2))) < 0.02 * span:
            continue  # the two halves came back together: no usable curve
        return points, span
    return None, None


def draw_word(rng):
    word = WORDS[rng.integers(len(WORDS))]
    style = rng.integers(5)
    if style == 1:
        word = word.lower()
    elif style == 2:
        word = word.upper()
    elif style == 3:
        word = "%s %d" % (word, rng.integers(1, 1000))
    return word


def fit_size(args, surface, word, curve, mapping, work):
    """The em size `--fit` picks (layout's report), else a rough estimate and the message."""
    cmd = [args.geotext, "layout", "--mesh", surface.path, "--text", word, "--curve", curve, "--fit",
           "--mapping", mapping, "--outlines", os.path.join(work, "outlines.json"),
           "--report", os.path.join(work, "layout.json")]
    rc, _, err, _, _ = run(cmd, args.timeout)
    if rc == 0:
        with open(os.path.join(work, "layout.json")) as f:
            return json.load(f)["size"], None
    return None, first_line(err) or "layout exit %s" % rc


def warned_about_defects(stderr, report, checked):
    """Whether the run said what is wrong with its file: an intersection, or (for a file that
    is only open) that the output is open."""
    texts = [line for line in stderr.splitlines() if line.startswith("warning:")]
    texts += report.get("warnings", [])
    for item in [report] + report.get("items", []):
        texts += item.get("warnings", [])
        if item.get("self_intersections", 0) > 0 or item.get("self_intersection_pairs", 0) > 0:
            return True
        if item.get("valid_solid") is False:
            return True
    if any("intersect" in t for t in texts):
        return True
    only_open = checked.get("closed") is False and not checked.get("self_intersection_pairs")
    return only_open and any("output is open" in t for t in texts)


def run_case(args, index, surfaces, work_root):
    rng = np.random.default_rng([args.seed, index])
    surface = surfaces[index % len(surfaces)]
    case = {"index": index, "mesh": surface.name}
    points, span = draw_curve(args, rng, surface)
    if points is None:
        case.update({"class": "unplaced", "message": "no front-facing spot with a full trace"})
        return case
    curve = ";".join(fmt_vec(p) for p in points)
    word = draw_word(rng)
    mapping = "dynamic" if rng.random() < 0.5 else "static"
    imprint = rng.random() < args.imprint_fraction
    fraction = rng.uniform(*args.offset_range)
    sign = 1.0 if rng.random() < 0.5 else -1.0
    work = tempfile.mkdtemp(prefix="case%04d_" % index, dir=work_root)
    out_dir = os.path.join(work, "out")
    os.mkdir(out_dir)
    size, layout_message = fit_size(args, surface, word, curve, mapping, work)
    if size is None:  # emboss lays out the same text: it should refuse it the same way
        size = span / max(1.0, 0.55 * len(word))
    offset = 0.0 if imprint else sign * fraction * size
    out, report_path = os.path.join(out_dir, "case.ply"), os.path.join(out_dir, "case.json")
    cmd = [args.geotext, "emboss", "--mesh", surface.path, "--text", word, "--curve", curve, "--fit",
           "--offset", "%.17g" % offset, "--mapping", mapping, "--out", out,
           "--report", report_path] + args.extra
    case.update({"word": word, "mapping": mapping, "size": size, "offset": offset, "span": span,
                 "command": shlex.join(cmd)})
    if layout_message:
        case["layout_message"] = layout_message
    rc, stdout, stderr, seconds, timed_out = run(cmd, args.timeout)
    case.update({"exit": rc, "seconds": round(seconds, 3)})
    report = {}
    if os.path.exists(report_path):
        try:
            with open(report_path) as f:
                report = json.load(f)
        except ValueError:
            pass
    checked = None
    if timed_out:
        cls, message = "hang", "no answer within %g s" % args.timeout
    elif rc < 0 or SANITIZER.search(stderr):
        cls = "crash"
        message = ("signal %d" % -rc) if rc < 0 else next(
            line for line in stderr.splitlines() if SANITIZER.search(line)).strip()
    elif rc == 0 and not os.path.exists(out):
        cls, message = "no_output", "exit 0 but %s was not written" % out
    elif rc == 0:
        checked = check_mesh(args.checker, out, args.timeout)
        if checked["valid"]:
            cls, message = "valid", ""
        else:
            cls = "invalid_warned" if warned_about_defects(stderr, report, checked) else "invalid_silent"
            message = checked.get("error") or "closed %s, %s self-intersection pairs, outward %s, volume %s" % (
                checked.get("closed"), checked.get("self_intersection_pairs"),
                checked.get("outward_oriented"), checked.get("bounds_volume"))
    elif rc == 1:
        left = sorted(os.listdir(out_dir))
        cls = "left_file" if left else "refused"
        message = first_line(stderr) + ("  [left: %s]" % ", ".join(left) if left else "")
    else:
        cls, message = "crash", "exit %d: %s" % (rc, first_line(stderr))
    case.update({"class": cls, "message": message})
    if checked is not None:
        case["check"] = {k: checked.get(k) for k in ("closed", "self_intersection_pairs",
                                                     "outward_oriented", "bounds_volume")}
        # geotext's own count beside the checker's (report items[].self_intersections)
        case["reported_pairs"] = sum(max(0, item.get("self_intersections", 0))
                                     for item in report.get("items", []))
    if args.out_dir and cls not in ("valid", "refused"):
        keep = os.path.join(args.out_dir, "case%04d_%s_%s" % (index, surface.name, cls))
        shutil.rmtree(keep, ignore_errors=True)
        shutil.copytree(out_dir, keep)
        repro = os.path.join(keep, "repro.sh")
        with open(repro, "w") as f:
            f.write("#!/bin/sh\n# %s\n%s\n" % (message.replace("\n", " "), shlex.join(
                [a if a not in (out, report_path) else os.path.join(keep, os.path.basename(a))
                 for a in cmd])))
        os.chmod(repro, 0o755)
        with open(os.path.join(keep, "stderr.txt"), "w") as f:
            f.write(stderr)
        with open(os.path.join(keep, "stdout.txt"), "w") as f:
            f.write(stdout)
        if checked is not None:
            with open(os.path.join(keep, "check.json"), "w") as f:
                json.dump(checked, f)
    shutil.rmtree(work, ignore_errors=True)
    return case


# ---------------------------------------------------------------------------------------------
# Set-up, tally, verdict

def die(message):
    print("reliability_sweep.py: " + message, file=sys.stderr)
    sys.exit(2)


def parse_args(argv):
    extra = []
    if "--" in argv:
        cut = argv.index("--")
        argv, extra = argv[:cut], argv[cut + 1:]
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--meshes", nargs="*", default=None,
                   help="mesh files (default: every *.ply in $GEOTEXT_TEST_MESHES, else in "
                        "../shared/meshes beside the checkout; none when that folder is absent)")
    p.add_argument("--shapes", default=",".join(SHAPES),
                   help="procedural shapes to add, comma-separated, or 'none' (default: all of %s)"
                        % ",".join(SHAPES))
    p.add_argument("--max-faces", type=int, default=None,
                   help="leave out meshes with more faces than this")
    p.add_argument("--count", type=int, default=150, help="placements (default 150)")
    p.add_argument("--seed", type=int, default=1, help="the sweep's seed (default 1)")
    p.add_argument("--jobs", type=int, default=1, help="placements run at once (default 1)")
    p.add_argument("--geotext", default=os.path.join(REPO, "build", "bin", "geotext"),
                   help="the geotext binary (default: build/bin/geotext)")
    p.add_argument("--checker", default=os.path.join(REPO, "build", "bin", "geotext_check_solid"),
                   help="the checker binary (default: build/bin/geotext_check_solid)")
    p.add_argument("--out-dir", help="keep every case that is neither valid nor refused here")
    p.add_argument("--imprint-fraction", type=float, default=0.1,
                   help="share of placements with offset 0 (default 0.1)")
    p.add_argument("--offset-range", default="0.02,0.25",
                   help="|offset| as a fraction of the em size, LO,HI (default 0.02,0.25)")
    p.add_argument("--min-valid", type=float, default=None,
                   help="fail when fewer valid results than this share on valid-solid inputs")
    p.add_argument("--timeout", type=float, default=120, help="seconds per command (default 120)")
    p.add_argument("--json", help="write the summary and every case here")
    args = p.parse_args(argv)
    args.extra = extra
    try:
        lo, hi = (float(x) for x in args.offset_range.split(","))
    except ValueError:
        p.error("--offset-range expects LO,HI")
    if not 0 <= lo <= hi:
        p.error("--offset-range needs 0 <= LO <= HI")
    args.offset_range = (lo, hi)
    if not 0 <= args.imprint_fraction <= 1:
        p.error("--imprint-fraction must lie in [0, 1]")
    if args.count < 1 or args.jobs < 1:
        p.error("--count and --jobs must be at least 1")
    shapes = [] if args.shapes == "none" else [s for s in args.shapes.split(",") if s]
    unknown = [s for s in shapes if s not in SHAPES]
    if unknown:
        p.error("unknown shape %s (known: %s)" % (", ".join(unknown), ", ".join(SHAPES)))
    args.shapes = shapes
    for tool in (args.geotext, args.checker):
        if not os.access(tool, os.X_OK):
            p.error("%s is not an executable (build it, or pass --geotext / --checker)" % tool)
    args.geotext, args.checker = os.path.abspath(args.geotext), os.path.abspath(args.checker)
    return args


def load_surfaces(args, work_root):
    files = args.meshes
    if files is None:
        files = sorted(os.path.join(TEST_MESHES, f) for f in os.listdir(TEST_MESHES)
                       if f.endswith(".ply")) if os.path.isdir(TEST_MESHES) else []
        if not files:
            print("no test meshes in %s: procedural shapes only" % TEST_MESHES)
    named = [(os.path.splitext(os.path.basename(f))[0], os.path.abspath(f)) for f in files]
    shape_dir = os.path.join(args.out_dir, "shapes") if args.out_dir else work_root
    os.makedirs(shape_dir, exist_ok=True)
    for shape in args.shapes:
        path = os.path.join(shape_dir, shape + ".ply")
        rc, _, err, _, _ = run([args.geotext, "make-mesh"] + SHAPES[shape] + ["--out", path],
                               args.timeout)
        if rc != 0:
            die("geotext make-mesh %s failed: %s" % (shape, first_line(err)))
        named.append((shape, path))
    if not named:
        die("no meshes: pass --meshes or --shapes")
    try:
        surfaces = [Surface(name, path) for name, path in named]
    except (OSError, ValueError) as e:
        die(str(e))
    if args.max_faces is not None:
        surfaces = [s for s in surfaces if s.faces <= args.max_faces]
        if not surfaces:
            die("no mesh has at most --max-faces %d faces" % args.max_faces)
    for s in surfaces:
        s.input = check_mesh(args.checker, s.path, args.timeout)
    return surfaces


def tally(cases):
    t = collections.Counter(c["class"] for c in cases)
    return [t[k] for k in CLASSES]


def print_table(surfaces, cases):
    rows = []
    for s in surfaces:
        mine = [c for c in cases if c["mesh"] == s.name]
        state = "valid" if s.input["valid"] else "INVALID"
        rows.append([s.name, "%d" % s.faces, state, "%d" % len(mine)] + ["%d" % n for n in tally(mine)])
    valid_inputs = {s.name for s in surfaces if s.input["valid"]}
    on_valid = [c for c in cases if c["mesh"] in valid_inputs]
    rows.append(["valid inputs", "", "", "%d" % len(on_valid)] + ["%d" % n for n in tally(on_valid)])
    rows.append(["all", "", "", "%d" % len(cases)] + ["%d" % n for n in tally(cases)])
    head = ["mesh", "faces", "input", "n"] + HEADERS
    width = [max(len(r[i]) for r in rows + [head]) for i in range(len(head))]
    line = lambda r: "  ".join(x.ljust(w) if i == 0 else x.rjust(w) for i, (x, w) in enumerate(zip(r, width)))
    print(line(head))
    for i, r in enumerate(rows):
        if i == len(surfaces):
            print("-" * len(line(head)))
        print(line(r))
    for s in surfaces:
        if not s.input["valid"]:
            v = s.input
            print("input %s is not a valid solid: %s" % (s.name, v.get("error") or
                  "oriented manifold %s, closed %s, %s self-intersection pairs, outward %s, volume %s" % (
                      v.get("oriented_manifold"), v.get("closed"), v.get("self_intersection_pairs"),
                      v.get("outward_oriented"), v.get("bounds_volume"))))


def verdict(args, surfaces, cases):
    valid_inputs = {s.name for s in surfaces if s.input["valid"]}
    failures = []
    for c in cases:
        bad = c["class"] in ("crash", "hang", "left_file", "no_output")
        if c["mesh"] in valid_inputs:
            allowed = "--allow-intersections" in args.extra
            bad = bad or c["class"] == "invalid_silent" or (c["class"] == "invalid_warned" and not allowed)
        if bad:
            failures.append("case %d (%s, %s): %s: %s" % (c["index"], c["mesh"], c.get("word"),
                                                         c["class"], c["message"]))
    placed = [c for c in cases if c["mesh"] in valid_inputs and c["class"] != "unplaced"]
    share = sum(c["class"] == "valid" for c in placed) / len(placed) if placed else None
    if args.min_valid is not None and (share is None or share < args.min_valid):
        failures.append("valid share %s below --min-valid %g" % (
            "n/a" if share is None else "%.3f" % share, args.min_valid))
    return share, len(placed), failures


def refusal_pattern(message):
    """A refusal without its numbers, text and glyph names, for counting alike ones."""
    message = re.sub(r"\(\"[^\"]*\"\)", "(TEXT)", message)
    message = re.sub(r"'[^']*'", "'G'", message)
    return re.sub(r"-?\d+(\.\d+)?(e[-+]?\d+)?", "#", message)[:100]


def main(argv):
    args = parse_args(argv)
    command = "cd %s && %s" % (shlex.quote(os.getcwd()),
                               shlex.join([sys.executable, os.path.abspath(__file__)] + argv))
    work_root = tempfile.mkdtemp(prefix="geotext_sweep_")
    try:
        if args.out_dir:
            os.makedirs(args.out_dir, exist_ok=True)
        surfaces = load_surfaces(args, work_root)
        start = time.monotonic()
        cases = [None] * args.count
        with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
            jobs = {pool.submit(run_case, args, i, surfaces, work_root): i for i in range(args.count)}
            for done, job in enumerate(concurrent.futures.as_completed(jobs), 1):
                c = job.result()
                cases[c["index"]] = c
                print("[%d/%d] case %d %s %r: %s %s" % (done, args.count, c["index"], c["mesh"],
                      c.get("word"), c["class"], c["message"][:160]), file=sys.stderr, flush=True)
        elapsed = time.monotonic() - start
    finally:
        shutil.rmtree(work_root, ignore_errors=True)

    print_table(surfaces, cases)
    share, placed, failures = verdict(args, surfaces, cases)
    refusals = collections.Counter(refusal_pattern(c["message"])
                                   for c in cases if c["class"] == "refused")
    if refusals:
        print("most frequent refusals:")
        for text, n in refusals.most_common(5):
            print("  %3d  %s" % (n, text))
    print("valid closed solids on valid-solid inputs: %s (%d placements)" % (
        "n/a" if share is None else "%.1f %%" % (100 * share), placed))
    print("time: %.0f s for %d placements, %d job(s)" % (elapsed, args.count, args.jobs))
    print("command: %s" % command)
    if args.json:
        summary = {"command": command, "seed": args.seed, "count": args.count, "extra": args.extra,
                   "valid_share_on_valid_inputs": share, "placements_on_valid_inputs": placed,
                   "seconds": round(elapsed, 1), "classes": CLASSES,
                   "meshes": [{"name": s.name, "file": s.path, "faces": s.faces, "input": s.input,
                               "tally": dict(zip(CLASSES, tally([c for c in cases if c["mesh"] == s.name])))}
                              for s in surfaces],
                   "total": dict(zip(CLASSES, tally(cases))), "failures": failures, "cases": cases}
        for m in summary["meshes"]:
            m["input"].pop("pairs", None)
        with open(args.json, "w") as f:
            json.dump(summary, f, indent=1)
    for f in failures:
        print("FAIL " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
