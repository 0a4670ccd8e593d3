# Shared by the editor's real-input tests (tests/gui/*_test.sh); source it after setting
# `geotext` (the binary), then call make_work. Input goes through XTEST (plain
# xdotool), which GLFW treats as real input; waits count the editor's redraws
# (xhelper.py frames) instead of sleeping, so a slow machine only makes a test slower.
# GEOTEXT_TEST_SHOTS=DIR keeps a PNG of the screen at each `shot` step, to look at.

XH="/usr/bin/python3 $(dirname "${BASH_SOURCE[0]}")/xhelper.py"
editor_pid=""
wid=""
shot_n=0

# Skips (exit 77) unless the tools are installed; re-runs the calling script under Xvfb.
need_xvfb() {
  for tool in xvfb-run xdotool /usr/bin/python3; do
    command -v "$tool" >/dev/null || { echo "skipped: $tool is not installed"; exit 77; }
  done
  /usr/bin/python3 -c "import Xlib" 2>/dev/null ||
    { echo "skipped: python3-xlib is not installed"; exit 77; }
  if [ -z "${GEOTEXT_IN_XVFB:-}" ]; then
    GEOTEXT_IN_XVFB=1 exec xvfb-run -a -s "-screen 0 1600x1000x24 +extension DAMAGE" "$0" "$@"
  fi
}

# make_work: the test's temp folder `work` (removed on exit), holding the editor's
# recovery file.
make_work() {
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  export GEOTEXT_RECOVERY_FILE="$work/state/recovery.json"
}
# json QUERY FILE...: the checks on project and recovery files (project_query.py).
json() { /usr/bin/python3 "$(dirname "${BASH_SOURCE[0]}")/project_query.py" "$@"; }

fail() {
  echo "FAILED: $*"
  shot "failure"
  echo "---- editor log ($work/editor.log) ----"
  cat "$work/editor.log" 2>/dev/null
  [ -n "$editor_pid" ] && kill "$editor_pid" 2>/dev/null
  exit 1
}

# start_editor ARGS...: runs the editor (cwd $work, so F12 shots land there) and waits
# for its window and for N frames after it.
start_editor() {
  # No leak check in a sanitizer build: Mesa's GL driver leaks a few bytes.
  (cd "$work" && ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0" exec "$geotext" "$@") \
    >>"$work/editor.log" 2>&1 &
  editor_pid=$!
  wid=$(timeout 60 xdotool search --sync --onlyvisible --name '^GeoText$' | head -1)
  [ -n "$wid" ] || fail "no editor window within 60 s"
  xdotool windowfocus --sync "$wid"
  $XH no-repeat
  frames 3
}

# wait_model X Y: waits until the screen at X,Y is no longer the background (or the dimmed
# background behind the "Loading" dialog): the mesh is loaded and drawn there.
wait_model() {
  wait_for 90 model_at "$1" "$2" || fail "no model drawn at $1,$2 within 90 s"
  frames 3
}
model_at() { [ "$($XH pixel "$1" "$2")" != "$($XH pixel 1590 60)" ]; }

# frames N: returns once the editor has drawn N more frames (input sent before is handled).
frames() { $XH frames "$wid" "$1" 60 || fail "the editor stopped drawing (waited for $1 frames)"; }

shot() {
  [ -n "${GEOTEXT_TEST_SHOTS:-}" ] || return 0
  mkdir -p "$GEOTEXT_TEST_SHOTS"
  $XH shot "$GEOTEXT_TEST_SHOTS/$(printf "%02d" "$shot_n")-$1.png"
  shot_n=$((shot_n + 1))
}

# click X Y [BUTTON]: moves there, lets the editor see the hover, clicks, waits until the
# press and the release have both been handled (a release seen late, after the next
# move, would read as a drag).
click() {
  xdotool mousemove --sync "$1" "$2"
  frames 2
  xdotool click "${3:-1}"
  frames 3
}

# drag X1 Y1 X2 Y2 [STEPS]: a left-button drag in STEPS moves, a frame between each.
drag() {
  local steps=${5:-8} i
  xdotool mousemove --sync "$1" "$2"
  frames 2
  xdotool mousedown 1
  frames 2
  for i in $(seq 1 "$steps"); do
    xdotool mousemove --sync $(($1 + ($3 - $1) * i / steps)) $(($2 + ($4 - $2) * i / steps))
    frames 1
  done
  frames 2
  xdotool mouseup 1
  frames 3
}

# key COMBO...: taps each combo (ctrl+a, Return) the way `xdotool key` does, press and
# release at once; the editor holds a release back to the next frame so that ImGui, which
# reads key state once a frame, still sees the press (run_editor.cpp).
key() {
  local combo
  for combo in "$@"; do
    xdotool key "$combo"
    frames 2
  done
}
type_text() { xdotool type --delay 60 "$1"; frames 3; }

# wait_for SECONDS CMD...: polls CMD (a test of some file, say) until it succeeds.
wait_for() {
  local end=$((SECONDS + $1))
  shift
  until "$@"; do
    [ $SECONDS -lt $end ] || return 1
    sleep 0.2
  done
}

# quit_editor [KEYS...]: Ctrl+Q, then KEYS for the unsaved-changes prompt; waits for exit.
quit_editor() {
  # Raw key events: the window may be gone before another frame is drawn.
  xdotool keydown ctrl q; sleep 0.5; xdotool keyup q ctrl
  if [ $# -gt 0 ]; then
    frames 3
    xdotool keydown "$1"; sleep 0.5; xdotool keyup "$1"
  fi
  local i
  for i in $(seq 1 100); do kill -0 "$editor_pid" 2>/dev/null || break; sleep 0.2; done
  kill -0 "$editor_pid" 2>/dev/null && fail "the editor did not quit"
  wait "$editor_pid" || fail "the editor exited with status $?"
  editor_pid=""
}
