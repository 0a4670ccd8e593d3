#!/usr/bin/env python3
"""Glyph outlines read with fontTools, independently of FreeType, for the tests.

    font_outline.py [--location AXIS=VALUE,...] FONT_FILE FACE_INDEX GLYPH_ID [GLYPH_ID ...]

prints one JSON object: {"units_per_em": U, "glyphs": {"ID": [CONTOUR, ...]}} where a
contour is a list of segments {"kind": "line"|"quadratic"|"cubic", "points": [[x, y], ...]}
(start point, control points, end point) in font units. TrueType's implied on-curve
points (the midpoint of two consecutive off-curve points) are computed exactly, every
contour is closed by a line back to its start when it does not end there, and segments
whose points all equal their start are left out, as the GeoText outline documents
(docs/CLI.md, outline). Contour direction and starting point are the font's own.
With --location, a variable font's outlines at those axis values (fontTools' own
interpolation of the gvar deltas, in user coordinates as `--variation` takes them).
Exit code 3 when fontTools is not installed.
"""
import json
import sys
from fractions import Fraction

try:
    from fontTools.pens.recordingPen import DecomposingRecordingPen
    from fontTools.ttLib import TTFont
except ImportError:
    sys.stderr.write("fontTools is not installed (Debian: python3-fonttools)\n")
    sys.exit(3)


def mid(a, b):
    return ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)


def exact(p):
    return (Fraction(p[0]), Fraction(p[1]))


def contours_of(recording):
    contours, segments, start, pen = [], [], None, None

    def add(kind, pts):
        nonlocal pen
        if all(q == pen for q in pts):
            return
        segments.append((kind, [pen] + list(pts)))
        pen = pts[-1]

    def close():
        nonlocal segments
        if start is not None and pen != start:
            add("line", [start])
        if segments:
            contours.append(segments)
        segments = []

    for op, args in recording:
        if op == "moveTo":
            close()
            start = pen = exact(args[0])
        elif op == "lineTo":
            add("line", [exact(args[0])])
        elif op == "curveTo":
            add("cubic", [exact(p) for p in args])
        elif op == "qCurveTo":
            pts = [None if p is None else exact(p) for p in args]
            if pts[-1] is None:
                # A contour of off-curve points only: it starts and ends at the implied
                # point between its last and first control points.
                off = pts[:-1]
                start = pen = mid(off[-1], off[0])
                pts = off + [start]
            off, end = pts[:-1], pts[-1]
            for i, c in enumerate(off):
                to = end if i + 1 == len(off) else mid(c, off[i + 1])
                add("quadratic", [c, to])
        elif op in ("closePath", "endPath"):
            close()
            start = None
    close()
    return contours


def main():
    args = sys.argv[1:]
    location = {}
    if args and args[0] == "--location":
        for part in args[1].split(","):
            tag, value = part.split("=")
            location[tag] = float(value)
        args = args[2:]
    path, face, ids = args[0], int(args[1]), [int(a) for a in args[2:]]
    font = TTFont(path, fontNumber=face, lazy=True)
    glyph_set = font.getGlyphSet(location=location) if location else font.getGlyphSet()
    out = {"units_per_em": font["head"].unitsPerEm, "glyphs": {}}
    for gid in ids:
        pen = DecomposingRecordingPen(glyph_set)
        glyph_set[font.getGlyphName(gid)].draw(pen)
        out["glyphs"][str(gid)] = [
            [{"kind": kind, "points": [[float(x), float(y)] for x, y in pts]} for kind, pts in c]
            for c in contours_of(pen.value)
        ]
    json.dump(out, sys.stdout)


if __name__ == "__main__":
    main()
