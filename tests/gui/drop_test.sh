#!/bin/bash
# Opening a mesh by drag-and-drop, by real input: under Xvfb the editor shows the bunny; the
# pointer moves over the 3D view and xhelper.py drops "my sphere.obj" there as a file
# manager would (XDND: Enter, Position, Status, Drop, the XdndSelection request for
# text/uri-list, Finished; the name's space goes %20-escaped). With unsaved work the editor
# asks first (Esc: stay, N: open anyway); then it must open the sphere: a click lands on it,
# and the recovery file names the sphere as its mesh.
# Usage: drop_test.sh PATH/TO/geotext. Exits 77 (skipped) without xvfb-run, xdotool or
# python3-xlib. GEOTEXT_TEST_SHOTS=DIR keeps a screenshot of each step.
set -u
geotext=${1:?usage: drop_test.sh GEOTEXT_BINARY}
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
need_xvfb "$@"
make_work
/usr/bin/python3 "$here/make_sphere.py" "$work/my sphere.obj"

start_editor "$here/../../assets/bunny.ply"
wait_model 800 700
shot bunny
# Unsaved work first: the drop then asks. Esc keeps the bunny; the second drop, N opens.
click 800 700
wait_for 30 json "$GEOTEXT_RECOVERY_FILE" points 1 || fail "the click on the bunny gave no point"
xdotool mousemove --sync 900 500
frames 2
$XH drop "$wid" 900 500 "$work/my sphere.obj" || fail "the editor did not take the drop"
frames 3
shot asks
key Escape
frames 10
model_at 1035 495 && fail "Esc at the unsaved-changes question still opened the dropped mesh"
$XH drop "$wid" 900 500 "$work/my sphere.obj" || fail "the editor did not take the second drop"
frames 3
key n
# The sphere (framed in the middle of the window) covers 1035,495, which the bunny does not.
wait_model 1035 495
shot dropped
click 1000 500
quit_editor n
json "$GEOTEXT_RECOVERY_FILE" mesh "my sphere.obj" ||
  fail "the dropped mesh was not opened: $(json "$GEOTEXT_RECOVERY_FILE" summary)"
json "$GEOTEXT_RECOVERY_FILE" on-sphere 2 ||
  fail "the click after the drop did not land on the sphere: $(json "$GEOTEXT_RECOVERY_FILE" summary)"
echo "drop: the dropped sphere opened and took a curve point"
