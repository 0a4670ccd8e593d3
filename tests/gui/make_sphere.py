#!/usr/bin/python3
# Writes a UV sphere of radius 2 as OBJ (48 segments, 24 rings), for the real-input tests.
# Usage: make_sphere.py OUT.obj
import math
import sys

r, seg, rings = 2.0, 48, 24
with open(sys.argv[1], "w") as f:
    f.write("v 0 %r 0\n" % r)
    for i in range(1, rings):
        t = math.pi * i / rings
        for j in range(seg):
            p = 2 * math.pi * j / seg
            f.write("v %r %r %r\n" % (r * math.sin(t) * math.sin(p), r * math.cos(t),
                                      r * math.sin(t) * math.cos(p)))
    f.write("v 0 %r 0\n" % -r)
    bottom = 2 + (rings - 1) * seg

    def ring(i, j):
        return 2 + (i - 1) * seg + j % seg

    for j in range(seg):
        f.write("f 1 %d %d\n" % (ring(1, j), ring(1, j + 1)))
    for i in range(1, rings - 1):
        for j in range(seg):
            a, b, c, d = ring(i, j), ring(i, j + 1), ring(i + 1, j), ring(i + 1, j + 1)
            f.write("f %d %d %d\nf %d %d %d\n" % (a, c, b, b, c, d))
    for j in range(seg):
        f.write("f %d %d %d\n" % (ring(rings - 1, j), bottom, ring(rings - 1, j + 1)))
