#!/bin/bash
# Text panel > Logo... by real input: under Xvfb, a project with one text item on the bunny;
# "Logo..." opens the file browser, the typed path of assets/logo.svg + Enter makes the item
# a logo (the recovery file names it, the panel lists it), and "Use text" makes it text
# again. Usage: logo_test.sh PATH/TO/geotext. Exits 77 (skipped) without xvfb-run, xdotool
# or python3-xlib. GEOTEXT_TEST_SHOTS=DIR keeps a screenshot of each step.
set -u
geotext=${1:?usage: logo_test.sh GEOTEXT_BINARY}
here=$(cd "$(dirname "$0")" && pwd)
source "$here/lib.sh"
need_xvfb "$@"
make_work

# Positions in the 1600x1000 window, measured once from screenshots: the Text panel's
# "Logo..." beside the text field, "Use text" below the logo's name, the file browser's
# path field (a modal centred on the window, file_browser.cpp).
LOGO_BUTTON="335 176"
USE_TEXT="106 193"
BROWSER_PATH="800 661"

"$geotext" emboss --mesh "$here/../../assets/bunny.ply" --text GeoText \
  --curve '-2,3,3.2;0,3.5,3.4;2,3,3.0' --save-project "$work/p.json" >/dev/null ||
  fail "could not write the starting project"
start_editor "$work/p.json"
wait_model 800 700
shot text
click $LOGO_BUTTON
click $BROWSER_PATH
key ctrl+a
type_text "$here/../../assets/logo.svg"
key Return
wait_for 30 json "$GEOTEXT_RECOVERY_FILE" svg logo.svg ||
  fail "Logo... did not make item 1 the logo: $(json "$GEOTEXT_RECOVERY_FILE" summary)"
shot logo
click $USE_TEXT
wait_for 30 json "$GEOTEXT_RECOVERY_FILE" svg "" ||
  fail "Use text did not take the logo away: $(json "$GEOTEXT_RECOVERY_FILE" summary)"
json "$GEOTEXT_RECOVERY_FILE" text GeoText ||
  fail "Use text did not keep the text: $(json "$GEOTEXT_RECOVERY_FILE" summary)"
shot text-again
quit_editor n
echo "logo: Logo... + typed path made item 1 logo.svg, Use text made it GeoText again"
