#!/bin/bash
# The editor shows the exact validity check (docs/USER_GUIDE.md, "Every output a valid
# solid"), by real input under Xvfb: a project engraves "HI" 0.3 deep into a plate 0.1
# thick, so the engraving goes through its bottom. The F12 screenshot shows red faces and
# the panel says "Not a valid solid"; "Use X" sets the largest valid offset (about -0.1),
# the red goes away and the panel says valid; Ctrl+Z brings the deep engraving back;
# Export (Ctrl+E) then asks first: Cancel writes no file, "Export anyway" writes it.
# Usage: validity_test.sh PATH/TO/geotext. Exits 77 (skipped) without xvfb-run, xdotool or
# python3-xlib. GEOTEXT_TEST_SHOTS=DIR keeps a screenshot of each step.
set -u
geotext=${1:?usage: validity_test.sh GEOTEXT_BINARY}
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
need_xvfb "$@"
make_work

# Positions in the 1600x1000 window, measured once from screenshots: the "Use X" button
# after "Largest valid offset: X" in the text panel (editor_panels.cpp draws it right after
# the curve buttons), the panel's validity line, the browser's path field (a 640x460
# modal centred on the window) and the export question's buttons (a modal whose bottom
# edge is anchored 80 px below the centre, so they do not move with the reason's length).
USE_BUTTON="250 571"
PANEL_VALIDITY="12 540 340 20" # X Y W H of the panel's "Not a valid solid" line
VIEW_RECT="380 40 1210 900"    # the 3D view right of the panel, above the status bar
BROWSER_PATH="800 661"
EXPORT_ANYWAY="601 561"
EXPORT_CANCEL="688 561"
ANYWAY_EDGE="552 566"          # inside each button, off its label: button blue while asked
CANCEL_EDGE="665 566"

"$geotext" make-mesh box --size 3,2,0.1 --subdivisions 24 --out "$work/plate.ply" >/dev/null ||
  fail "make-mesh box failed"
cat > "$work/plate.json" <<JSON
{"version": 1, "mesh": "plate.ply", "items": [{"text": "HI", "size": 0.4, "align": "center",
 "offset": -0.3, "normal_mode": "vertex",
 "curve": [{"position": [-0.6, 0, 0.05]}, {"position": [0, 0, 0.05]}, {"position": [0.6, 0, 0.05]}]}]}
JSON

# f12 NAME: takes an F12 screenshot (the editor writes geotext-screenshot-N.png in its
# folder, $work), keeps a copy as f12-NAME.png under GEOTEXT_TEST_SHOTS and sets `red` to
# its red pixels in the 3D view, `panel_red` to those of the panel's validity line.
f12_n=0
f12() {
  f12_n=$((f12_n + 1))
  local png="$work/geotext-screenshot-$f12_n.png"
  key F12
  wait_for 30 test -s "$png" || fail "F12 wrote no $png"
  frames 2
  if [ -n "${GEOTEXT_TEST_SHOTS:-}" ]; then
    mkdir -p "$GEOTEXT_TEST_SHOTS"
    cp "$png" "$GEOTEXT_TEST_SHOTS/f12-$1.png"
  fi
  red=$($XH red "$png" $VIEW_RECT) || fail "cannot read $png"
  panel_red=$($XH red "$png" $PANEL_VALIDITY) || fail "cannot read $png"
  echo "$1: $red red pixels in the view, $panel_red in the panel's validity line"
}
# settled: the build finished and the frame stopped changing.
settled() { $XH settle 0 0 1600 1000 120 >/dev/null || fail "the editor did not settle"; }

# export FILE: Ctrl+E, the path into the browser, Enter.
export() {
  key ctrl+e
  click $BROWSER_PATH
  key ctrl+a
  type_text "$1"
  key Return
}
# export_asks FILE: exports, waits for the question (its two buttons) and checks that
# nothing is written while it is asked.
export_asks() {
  export "$1"
  wait_for 60 asked || fail "Export of an invalid result did not ask"
  frames 5
  shot asks
  [ ! -e "$1" ] || fail "$1 was written before the question was answered"
}
button_at() {
  local r g b
  read -r r g b <<<"$($XH pixel "$1" "$2")"
  [ "$b" -gt 90 ] && [ "$b" -gt $((r + 40)) ]
}
asked() { button_at $ANYWAY_EDGE && button_at $CANCEL_EDGE; }

start_editor "$work/plate.json"
wait_model 800 500
# The project opens looking straight at the plate, where the walls of the engraving are
# edge-on: orbit down onto it (a drag on the background) and zoom toward the text.
drag 1300 150 1250 250
xdotool mousemove --sync 795 470
frames 2
for i in 1 2 3 4 5 6; do xdotool click 4; frames 2; done
xdotool mousemove --sync 1500 900
settled
shot invalid
f12 invalid
[ "$red" -gt 500 ] || fail "no red faces where the engraving goes through the plate ($red red pixels)"
[ "$panel_red" -gt 20 ] || fail "the panel does not say 'Not a valid solid'"

click $USE_BUTTON
wait_for 30 json "$GEOTEXT_RECOVERY_FILE" offset-in -0.1 -0.099 ||
  fail "'Use' did not set the largest valid offset: $(json "$GEOTEXT_RECOVERY_FILE" summary)"
settled
shot valid
f12 valid
[ "$red" -lt 20 ] || fail "red faces remain at the largest valid offset ($red red pixels)"
[ "$panel_red" -eq 0 ] || fail "the panel still says 'Not a valid solid'"
# A valid result exports without a question.
export "$work/valid.glb"
wait_for 60 test -s "$work/valid.glb" || fail "Export of the valid result did not write $work/valid.glb"
asked && fail "Export of a valid result asked"

# Undo: the deep engraving and its red come back.
key ctrl+z
wait_for 30 json "$GEOTEXT_RECOVERY_FILE" offset-in -0.3 -0.3 ||
  fail "Ctrl+Z did not restore the offset: $(json "$GEOTEXT_RECOVERY_FILE" summary)"
settled
f12 undone
[ "$red" -gt 500 ] || fail "Ctrl+Z did not bring the red faces back ($red red pixels)"

export_asks "$work/cancelled.glb"
click $EXPORT_CANCEL
frames 10
asked && fail "the question stayed up after Cancel"
[ ! -e "$work/cancelled.glb" ] || fail "Cancel wrote $work/cancelled.glb"
shot cancelled

export_asks "$work/anyway.glb"
click $EXPORT_ANYWAY
wait_for 60 test -s "$work/anyway.glb" || fail "'Export anyway' did not write $work/anyway.glb"
head -c 4 "$work/anyway.glb" | grep -q glTF || fail "$work/anyway.glb is not a GLB"
shot exported
quit_editor   # back at the opened state after the undo: nothing unsaved
echo "validity: red faces, Use the largest valid offset, undo, and the export question all worked"
