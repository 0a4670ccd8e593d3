#!/bin/bash
# Real-input test of the editor: under Xvfb, open the editor on a generated
# sphere, click three points on the model with xdotool, quit without saving; the recovery
# file must then hold one text item whose curve has three points on the sphere.
# Usage: xdotool_test.sh PATH/TO/geotext. Exits 77 (skipped) without xvfb-run or xdotool.
set -u
geotext=${1:?usage: xdotool_test.sh GEOTEXT_BINARY}
for tool in xvfb-run xdotool python3; do
  command -v "$tool" >/dev/null || { echo "skipped: $tool is not installed"; exit 77; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export GEOTEXT_RECOVERY_FILE="$work/state/recovery.json"

# A UV sphere of radius 2 as OBJ (no dependency on the other verbs).
python3 "$(dirname "$0")/make_sphere.py" "$work/sphere.obj"

cat > "$work/drive.sh" <<DRIVE
#!/bin/bash
set -u
# No leak check for the editor in a sanitizer build: Mesa's GL driver leaks a few bytes.
ASAN_OPTIONS="\${ASAN_OPTIONS:-}:detect_leaks=0" "$geotext" "$work/sphere.obj" > "$work/editor.log" 2>&1 &
pid=\$!
wid=\$(timeout 60 xdotool search --sync --onlyvisible --name '^GeoText\$' | head -1)
[ -n "\$wid" ] || { echo "no editor window"; kill \$pid; exit 1; }
sleep 4   # the mesh loads in the background
# GLFW ignores synthetic (XSendEvent) keys, so focus the window and type through XTEST.
xdotool windowfocus --sync \$wid
# The sphere is framed in the middle of the 1600x1000 window, right of the text panel.
for xy in "820 480" "900 500" "980 530"; do
  xdotool mousemove --window \$wid \$xy
  sleep 0.4
  xdotool click 1
  sleep 0.6
done
[ -n "\${GEOTEXT_TEST_SHOT:-}" ] && { xdotool key F12; sleep 1; }
xdotool key --delay 80 ctrl+q
sleep 0.8
xdotool key --delay 80 n    # "Don't save": the work stays in the recovery file
for i in \$(seq 1 50); do kill -0 \$pid 2>/dev/null || break; sleep 0.2; done
if kill -0 \$pid 2>/dev/null; then echo "editor did not quit"; kill \$pid; exit 1; fi
wait \$pid
DRIVE
chmod +x "$work/drive.sh"
if ! xvfb-run -a -s "-screen 0 1600x1000x24" "$work/drive.sh"; then
  cat "$work/editor.log"
  exit 1
fi

python3 - "$GEOTEXT_RECOVERY_FILE" <<'PY'
import json, math, sys
try:
    doc = json.load(open(sys.argv[1]))
except OSError as e:
    sys.exit("no recovery file: %s" % e)
items = doc["items"]
assert len(items) == 1, "expected one text item, got %d" % len(items)
curve = items[0]["curve"]
assert len(curve) == 3, "expected 3 curve points, got %d" % len(curve)
for p in curve:
    r = math.sqrt(sum(c * c for c in p["position"]))
    assert abs(r - 2.0) < 0.01, "point %r is not on the sphere (|p| = %g)" % (p["position"], r)
    assert p["face"] >= 0 and abs(sum(p["bary"]) - 1) < 1e-9
assert doc["geotext_recovery"]["clean_exit"] is True
print("recovery file holds a 3-point curve on the sphere")
PY
