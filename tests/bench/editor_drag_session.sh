#!/bin/bash
# The interactive half of the editor drag benchmark (docs/BENCHMARKS.md "Editor:
# live preview on 350k faces"): under Xvfb, opens the editor on the 346k armadillo
# (armadillo_43k.ply of the test meshes, $GEOTEXT_TEST_MESHES or else ../shared/meshes beside
# the checkout, split 1-to-4 once as in the paper benchmark; a 327,680-face icosphere from
# `geotext make-mesh` when that file is absent), takes a
# screenshot while it loads, clicks three curve points, then drags the middle one with
# xdotool (mousedown, STEPS mousemoves, mouseup) and quits. The editor writes its frame log
# (GEOTEXT_FRAME_LOG) and the summary is printed: per-frame milliseconds of the UI thread
# split into update / ui / draw / swap, for the dragging frames. Each input event waits
# for the editor's next frames (the log tells), so slow software-rendered frames lose none.
# Usage: editor_drag_session.sh GEOTEXT_BINARY OUT_DIR [STEPS]
set -eu
geotext=${1:?usage: editor_drag_session.sh GEOTEXT_BINARY OUT_DIR [STEPS]}
out=${2:?usage: editor_drag_session.sh GEOTEXT_BINARY OUT_DIR [STEPS]}
steps=${3:-120}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
out=$(cd "$out" && pwd)
export GEOTEXT_RECOVERY_FILE="$out/recovery.json"
rm -f "$GEOTEXT_RECOVERY_FILE"
shared="${GEOTEXT_TEST_MESHES:-$here/../../../shared/meshes}/armadillo_43k.ply"
model="$out/model_350k.ply"
if [ ! -f "$model" ]; then
  if [ -f "$shared" ]; then
    /usr/bin/python3 - "$shared" "$model" <<'PY'
# 1-to-4 midpoint split of a binary little-endian PLY (float xyz, uchar/int faces), the
# same split as core/mesh's subdivide_midpoint, written as binary PLY.
import struct, sys
data = open(sys.argv[1], "rb").read()
end = data.index(b"end_header\n") + len(b"end_header\n")
header = data[:end].decode()
nv = int(header.split("element vertex ")[1].split()[0])
nf = int(header.split("element face ")[1].split()[0])
verts = [struct.unpack_from("<3f", data, end + 12 * i) for i in range(nv)]
off = end + 12 * nv
faces = []
for _ in range(nf):
    n = data[off]
    faces.append(struct.unpack_from("<3i", data, off + 1))
    off += 1 + 4 * n
mid = {}
def m(a, b):
    k = (min(a, b), max(a, b))
    if k not in mid:
        mid[k] = len(verts)
        verts.append(tuple((verts[a][i] + verts[b][i]) / 2 for i in range(3)))
    return mid[k]
out = []
for a, b, c in faces:
    ab, bc, ca = m(a, b), m(b, c), m(c, a)
    out += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
with open(sys.argv[2], "wb") as f:
    f.write(("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\n"
             "property float y\nproperty float z\nelement face %d\n"
             "property list uchar int vertex_indices\nend_header\n" % (len(verts), len(out))).encode())
    f.write(b"".join(struct.pack("<3f", *v) for v in verts))
    f.write(b"".join(struct.pack("<B3i", 3, *t) for t in out))
PY
  else
    "$geotext" make-mesh sphere --subdivisions 7 --noise 0.02 --out "$model"
  fi
fi

cat > "$out/grab.py" <<'PY'
# Screenshot of the X display (DISPLAY) as PNG, with python3-xlib and zlib only.
import struct, sys, zlib
from Xlib import X, display
d = display.Display()
root = d.screen().root
g = root.get_geometry()
raw = root.get_image(0, 0, g.width, g.height, X.ZPixmap, 0xffffffff).data
rows = b"".join(b"\0" + bytes(c for i in range(g.width) for c in (raw[(y * g.width + i) * 4 + 2], raw[(y * g.width + i) * 4 + 1], raw[(y * g.width + i) * 4])) for y in range(g.height))
chunk = lambda t, b: struct.pack(">I", len(b)) + t + b + struct.pack(">I", zlib.crc32(t + b))
open(sys.argv[1], "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", g.width, g.height, 8, 2, 0, 0, 0)) + chunk(b"IDAT", zlib.compress(rows, 6)) + chunk(b"IEND", b""))
PY

cat > "$out/drive.sh" <<DRIVE
#!/bin/bash
set -u
log="$out/frames.csv"
export GEOTEXT_FRAME_LOG="\$log"
frames() { [ -f "\$log" ] && echo \$(( \$(wc -l < "\$log") - 1 )) || echo 0; }
# Input is read once per frame, and a software-rendered frame of 350k faces can take
# seconds here: wait for N more frames after each action so no press, move or release is
# merged with the next one (a merged click would read as a drag).
wait_frames() { local until=\$(( \$(frames) + \$1 )); for i in \$(seq 1 600); do [ \$(frames) -ge \$until ] && return; sleep 0.05; done; }
ASAN_OPTIONS="\${ASAN_OPTIONS:-}:detect_leaks=0" "$geotext" "$model" > "$out/editor.log" 2>&1 &
pid=\$!
wid=\$(timeout 60 xdotool search --sync --onlyvisible --name '^GeoText\$' | head -1)
[ -n "\$wid" ] || { echo "no editor window"; kill \$pid; exit 1; }
wait_frames 3
/usr/bin/python3 "$out/grab.py" "$out/loading.png" || true   # the progress bar
# Loaded: a frame with loading = 0 after the first.
for i in \$(seq 1 1200); do tail -n +3 "\$log" | cut -d, -f12 | grep -q '^0\$' && break; sleep 0.1; done
wait_frames 3
xdotool windowfocus --sync \$wid
# Three points across the model's belly, framed in the middle of the 1600x1000 window.
click() {
  xdotool mousemove --window \$wid \$1 \$2; wait_frames 2
  xdotool mousedown 1; wait_frames 2
  xdotool mouseup 1; wait_frames 2
}
click 400 400   # an empty spot first: the window takes focus, nothing is placed
for xy in "770 480" "830 480" "890 480"; do click \$xy; done
click 25 251    # "Fit to curve": the text is sized to the curve, so it always lays out
wait_frames 3
/usr/bin/python3 "$out/grab.py" "$out/before_drag.png" || true
xdotool mousemove --window \$wid 830 480; wait_frames 2
xdotool mousedown 1; wait_frames 2
for i in \$(seq 1 $steps); do
  y=\$(( 480 + (i % 40 < 20 ? i % 40 : 40 - i % 40) * 2 ))
  x=\$(( 830 + (i % 60 < 30 ? i % 60 : 60 - i % 60) ))
  xdotool mousemove --window \$wid \$x \$y
  wait_frames 1
done
xdotool mouseup 1
wait_frames 3
/usr/bin/python3 "$out/grab.py" "$out/after_drag.png" || true
xdotool key --delay 80 ctrl+q; wait_frames 3; xdotool key --delay 80 n
for i in \$(seq 1 300); do kill -0 \$pid 2>/dev/null || break; sleep 0.2; done
# The log is flushed every frame, so a slow exit (the worker finishing a build) loses nothing.
kill -0 \$pid 2>/dev/null && { echo "note: the editor had not quit after 60 s; stopped"; kill \$pid; }
wait \$pid || true
DRIVE
chmod +x "$out/drive.sh"
xvfb-run -a -s "-screen 0 1600x1000x24" "$out/drive.sh" || { cat "$out/editor.log"; exit 1; }

/usr/bin/python3 - "$out/frames.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
def stats(sel, key):
    v = sorted(float(r[key]) for r in sel)
    if not v: return "-"
    return "median %.2f  p95 %.2f  max %.2f" % (v[len(v) // 2], v[min(len(v) - 1, int(0.95 * len(v)))], v[-1])
for name, sel in (("dragging", [r for r in rows if r["dragging"] == "1"]),
                  ("dragging, preview recomputed", [r for r in rows if r["dragging"] == "1" and r["previews"] != "0"]),
                  ("loading", [r for r in rows if r["loading"] == "1"]),
                  ("all", rows)):
    print("%s: %d frames" % (name, len(sel)))
    for k in ("update_ms", "update_cpu_ms", "ui_ms", "draw_ms", "swap_ms"):
        print("  %-14s %s" % (k, stats(sel, k)))
    if sel:
        tot = sorted(sum(float(r[k]) for k in ("update_ms", "ui_ms", "draw_ms", "swap_ms")) for r in sel)
        print("  %-14s median %.2f  p95 %.2f" % ("frame_ms", tot[len(tot) // 2], tot[min(len(tot) - 1, int(0.95 * len(tot)))]))
PY
