#!/bin/bash
# The editor's whole user workflow by real input (XTEST through xdotool, under Xvfb): open
# the bunny, click a 4-point curve, type "GeoText", choose Liberation Serif in the font
# combo's search, drag the Offset slider from engraved to embossed, drag a curve point,
# Ctrl+Z, save the project through the file browser (Ctrl+S), export a GLB through File >
# Export..., quit; then check the files from outside (the GLB with Khronos' glTF-Validator
# when installed) and reopen the project in the editor.
# Usage: workflow_test.sh PATH/TO/geotext. Exits 77 (skipped) without xvfb-run, xdotool or
# python3-xlib. GEOTEXT_TEST_SHOTS=DIR keeps a screenshot of each step.
set -u
geotext=${1:?usage: workflow_test.sh GEOTEXT_BINARY}
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
need_xvfb "$@"
make_work

# Screen positions in the 1600x1000 window. The text panel is fixed by
# editor_panels.cpp (360 px wide at 8,8+menu; 15 px DejaVu Sans UI font), the file
# browser is a 640x460 modal centred on the window; measured once from screenshots.
TEXT_FIELD="140 177"
FONT_COMBO="140 202"
FONT_FIRST_MATCH="70 272"     # the first family under "(default)" once filtered
OFFSET_LEFT="18 402"          # the Offset slider's ends: -depth (engraved), +depth (embossed)
OFFSET_RIGHT=268
BROWSER_PATH="800 661"        # the file browser's path field
MENU_FILE="22 10"
MENU_EXPORT="40 139"
# The bunny as it first opens: four points along its back, left to right.
POINTS=("700 640" "800 615" "900 605" "1000 625")
TEXT_RECT="600 500 420 200"   # where the text appears on the model

start_editor "$here/../../assets/bunny.ply"
wait_model 800 700
shot opened

for p in "${POINTS[@]}"; do click $p; done
wait_for 30 json "$GEOTEXT_RECOVERY_FILE" points 4 ||
  fail "4 clicks did not give a 4-point curve (recovery: $(json "$GEOTEXT_RECOVERY_FILE" summary))"
json "$GEOTEXT_RECOVERY_FILE" curve > "$work/curve-clicked.json"
shot curve

# Text: the default item already reads "GeoText", so first type something else and see
# it arrive, then select all and type "GeoText".
click $TEXT_FIELD
key ctrl+a
type_text "Hello"
key Return
wait_for 30 json "$GEOTEXT_RECOVERY_FILE" text Hello ||
  fail "typing into the Text field did not change the text ($(json "$GEOTEXT_RECOVERY_FILE" summary))"
click $TEXT_FIELD
key ctrl+a
type_text "GeoText"
key Return
shot text

# Font: the combo's popup has its search field focused.
click $FONT_COMBO
type_text "Liberation Serif"
shot font-search
click $FONT_FIRST_MATCH
shot font

# Offset: press at the slider's left end (engraved), slide to its right end (embossed).
read -r ox oy <<<"$OFFSET_LEFT"
xdotool mousemove --sync "$ox" "$oy"
frames 2
xdotool mousedown 1
frames 3
engraved=$($XH settle $TEXT_RECT 60) || fail "the view did not settle while engraved"
shot engraved
for x in $(seq $((ox + 25)) 25 "$OFFSET_RIGHT") "$OFFSET_RIGHT"; do
  xdotool mousemove --sync "$x" "$oy"
  frames 1
done
frames 3
embossed=$($XH settle $TEXT_RECT 60) || fail "the view did not settle while embossed"
xdotool mouseup 1
frames 3
shot embossed
[ "$engraved" != "$embossed" ] || fail "the view did not change from engraved to embossed"

# Move the second point, see it moved, undo.
read -r px py <<<"${POINTS[1]}"
drag "$px" "$py" $((px + 30)) $((py + 65))
wait_for 30 json "$GEOTEXT_RECOVERY_FILE" moved "$work/curve-clicked.json" 1 ||
  fail "dragging point 2 did not move it ($(json "$GEOTEXT_RECOVERY_FILE" summary))"
shot moved
key ctrl+z
frames 3
shot undone

# Save: Ctrl+S opens the browser (no file yet); type the path, Enter.
mkdir -p "$work/saved"
key ctrl+s
shot save-browser
click $BROWSER_PATH
key ctrl+a
type_text "$work/saved/project.json"
key Return
wait_for 30 test -s "$work/saved/project.json" || fail "Ctrl+S did not write $work/saved/project.json"

# Export through the File menu.
click $MENU_FILE
click $MENU_EXPORT
shot export-browser
click $BROWSER_PATH
key ctrl+a
type_text "$work/out.glb"
key Return
wait_for 60 test -s "$work/out.glb" || fail "File > Export did not write $work/out.glb"
shot exported
quit_editor   # saved, so no question

# From outside: the project and the GLB.
project="$work/saved/project.json"
json "$project" check-item GeoText "Liberation Serif" ||
  fail "the saved project is not what was typed/chosen: $(json "$project" summary)"
json "$project" offset-positive || fail "the saved offset is not embossed: $(json "$project" summary)"
json "$project" same-curve "$work/curve-clicked.json" ||
  fail "undo did not put point 2 back: $(json "$project" summary)"
head -c 4 "$work/out.glb" | grep -q glTF || fail "$work/out.glb is not a GLB"
validator=${GEOTEXT_GLTF_VALIDATOR:-${GEOTEXT_TOOLS_DIR:+$GEOTEXT_TOOLS_DIR/node_modules/gltf-validator}}
if command -v node >/dev/null && [ -n "$validator" ] && [ -f "$validator/package.json" ]; then
  node "$here/../tools/validate_gltf.js" "$validator" "$work/out.glb" > "$work/validator.json" ||
    fail "glTF-Validator rejects the export: $(grep -m3 -A2 '"code"' "$work/validator.json")"
  grep -q '"numErrors": 0' "$work/validator.json" || fail "glTF-Validator reports errors"
  echo "glTF-Validator: 0 errors"
else
  echo "note: glTF-Validator not installed (GEOTEXT_TOOLS_DIR); GLB validation skipped"
fi

# Reopen the saved project: it comes back with its item; one more click lands on its
# curve (5 points) and the recovery file says which project it belongs to.
rm -f "$GEOTEXT_RECOVERY_FILE"
start_editor "$project"
wait_model 800 500
shot reopened
click 800 500
quit_editor n
json "$GEOTEXT_RECOVERY_FILE" reopened "$project" GeoText 5 ||
  fail "the reopened project did not hold the saved item: $(json "$GEOTEXT_RECOVERY_FILE" summary)"
echo "workflow: curve, text, font, offset, drag, undo, save, export and reopen all worked"
