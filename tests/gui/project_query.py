#!/usr/bin/python3
# Checks on a project or recovery file for the real-input tests; exit 0 when it holds.
#   project_query.py FILE summary                     one line about the file (for messages)
#   project_query.py FILE points N                    item 1's curve has N points
#   project_query.py FILE text TEXT                   item 1's text is TEXT
#   project_query.py FILE curve                       prints item 1's point positions (JSON)
#   project_query.py FILE moved CURVE.json K          point K moved from CURVE.json, no other
#   project_query.py FILE same-curve CURVE.json       the points are those of CURVE.json
#   project_query.py FILE check-item TEXT FONT        one item, with that text and font
#   project_query.py FILE offset-positive             item 1 is embossed (offset > 0)
#   project_query.py FILE offset-in LO HI             item 1's offset is in [LO, HI]
#   project_query.py FILE reopened PROJECT TEXT N     a recovery file of PROJECT whose one
#                                                     item reads TEXT on an N-point curve
#   project_query.py FILE mesh NAME                   the project's mesh file is named NAME
#   project_query.py FILE svg NAME                    item 1's logo file is named NAME ("" for
#                                                     none: a text item)
#   project_query.py FILE on-sphere R                 every curve point is at distance R
#                                                     from the origin
import json
import math
import os
import sys


def close(a, b):
    return math.dist(a, b) < 1e-9 * max(1.0, math.hypot(*a))


def main(argv):
    path, cmd, args = argv[1], argv[2], argv[3:]
    try:
        with open(path) as f:
            doc = json.load(f)
    except (OSError, ValueError) as e:
        if cmd == "summary":
            print("unreadable: %s" % e)
        return 1
    items = doc.get("items", [])
    first = items[0] if items else {}
    curve = [p["position"] for p in first.get("curve", [])]
    if cmd == "summary":
        print("%d items; item 1: text %r, font %r, offset %r, %d points, mesh %r" % (
            len(items), first.get("text"), first.get("font"), first.get("offset"), len(curve),
            doc.get("mesh")))
        return 0
    if cmd == "points":
        return 0 if len(curve) == int(args[0]) else 1
    if cmd == "text":
        return 0 if first.get("text") == args[0] else 1
    if cmd == "curve":
        print(json.dumps(curve))
        return 0
    if cmd in ("moved", "same-curve"):
        with open(args[0]) as f:
            before = json.load(f)
        if len(before) != len(curve):
            return 1
        changed = [k for k, (a, b) in enumerate(zip(before, curve)) if not close(a, b)]
        return 0 if changed == ([int(args[1])] if cmd == "moved" else []) else 1
    if cmd == "check-item":
        return 0 if len(items) == 1 and first.get("text") == args[0] and \
            first.get("font") == args[1] else 1
    if cmd == "offset-positive":
        return 0 if first.get("offset", 0) > 0 else 1
    if cmd == "offset-in":
        return 0 if float(args[0]) <= first.get("offset", math.nan) <= float(args[1]) else 1
    if cmd == "reopened":
        rec = doc.get("geotext_recovery", {})
        same = os.path.realpath(rec.get("project_file", "")) == os.path.realpath(args[0])
        return 0 if same and len(items) == 1 and first.get("text") == args[1] and \
            len(curve) == int(args[2]) else 1
    if cmd == "mesh":
        return 0 if os.path.basename(doc.get("mesh", "")) == args[0] else 1
    if cmd == "svg":
        return 0 if os.path.basename(first.get("svg", "")) == args[0] else 1
    if cmd == "on-sphere":
        return 0 if curve and all(abs(math.hypot(*p) - float(args[0])) < 0.01 for p in curve) else 1
    sys.exit("unknown check %r" % cmd)


if __name__ == "__main__":
    sys.exit(main(sys.argv))
