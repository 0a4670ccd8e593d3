#!/bin/bash
# File > Open by real input (the ImGui file browser's path field and extension filter):
# under Xvfb, on the bunny, File > Open..., type a folder into the path field (Enter goes
# there), switch the extension filter to "All files" (the .txt then lists before the sphere,
# so the sphere's row only holds it when the filter worked), click the sphere's row, Open.
# Then Ctrl+O and type a full file name (with a space) + Enter, answering N to the
# unsaved-changes question. Each opened mesh takes a click; the recovery file names it.
# Usage: file_dialog_test.sh PATH/TO/geotext. Exits 77 (skipped) without xvfb-run, xdotool
# or python3-xlib. GEOTEXT_TEST_SHOTS=DIR keeps a screenshot of each step.
set -u
geotext=${1:?usage: file_dialog_test.sh GEOTEXT_BINARY}
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
need_xvfb "$@"
make_work
mkdir -p "$work/meshes/sub"
/usr/bin/python3 "$here/make_sphere.py" "$work/meshes/b-sphere.obj"
echo "not a mesh" > "$work/meshes/a-notes.txt"
cp "$here/../../assets/bunny.ply" "$work/meshes/sub/bunny copy.ply"

# Positions in the 1600x1000 window: the File menu, and the file browser (a 640x460 modal
# centred on the window, file_browser.cpp); measured once from screenshots.
MENU_FILE="22 10"
MENU_OPEN="35 36"
BROWSER_PATH="800 661"
BROWSER_FILTER="600 685"
FILTER_ALL_FILES="520 750"    # third entry of File > Open's filter list
BROWSER_ROW3="560 377"        # third row of the folder listing
BROWSER_OPEN="814 686"

start_editor "$here/../../assets/bunny.ply"
wait_model 800 700
click $MENU_FILE
click $MENU_OPEN
click $BROWSER_PATH
key ctrl+a
type_text "$work/meshes"
key Return
shot folder
click $BROWSER_FILTER
click $FILTER_ALL_FILES
click $BROWSER_ROW3
shot all-files
click $BROWSER_OPEN
# The sphere covers 1035,495, which the bunny does not.
wait_model 1035 495
shot sphere
click 1000 500
wait_for 30 json "$GEOTEXT_RECOVERY_FILE" mesh b-sphere.obj ||
  fail "File > Open did not open b-sphere.obj: $(json "$GEOTEXT_RECOVERY_FILE" summary)"
json "$GEOTEXT_RECOVERY_FILE" on-sphere 2 ||
  fail "the click did not land on the sphere: $(json "$GEOTEXT_RECOVERY_FILE" summary)"

key ctrl+o
click $BROWSER_PATH
key ctrl+a
type_text "$work/meshes/sub/bunny copy.ply"
key Return
frames 3
shot asks
key n   # the sphere has an unsaved point: "Don't save"
# The bunny's foot is at 610,750, outside the sphere.
wait_model 610 750
shot bunny-copy
click 800 700
quit_editor n
json "$GEOTEXT_RECOVERY_FILE" mesh "bunny copy.ply" ||
  fail "Ctrl+O with a typed path did not open 'bunny copy.ply': $(json "$GEOTEXT_RECOVERY_FILE" summary)"
json "$GEOTEXT_RECOVERY_FILE" points 1 ||
  fail "the click did not land on the bunny: $(json "$GEOTEXT_RECOVERY_FILE" summary)"
echo "file dialog: typed folder + filter + row + Open, and a typed file name + Enter, both opened"
