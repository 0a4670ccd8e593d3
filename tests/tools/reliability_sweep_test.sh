#!/usr/bin/env bash
# ctest reliability.sweep: scripts/reliability_sweep.py with a fixed seed over the shared
# test meshes up to 150,000 faces ($GEOTEXT_TEST_MESHES, else ../shared/meshes beside the
# checkout, when present; the 269k-face Igea alone would take most of the minute) and the
# procedural shapes, which alone make the sweep when the folder is absent. Fails on any
# crash, hang, left file or invalid solid written with exit 0, and below 85 % valid solids
# on valid-solid inputs (21 placements here, so one refusal is 5 %: the rate itself is
# measured by the large sweep in docs/BENCHMARKS.md, "Reliability"). Failed cases are kept
# in OUT_DIR. Exit 77 (skipped) without numpy.
# Usage: reliability_sweep_test.sh GEOTEXT CHECKER OUT_DIR [SECONDS_PER_COMMAND [COUNT]]
set -u
here=$(cd "$(dirname "$0")" && pwd)
[ -x /usr/bin/python3 ] || { echo "skipped: /usr/bin/python3 is not installed"; exit 77; }
/usr/bin/python3 -c "import numpy" 2>/dev/null ||
  { echo "skipped: python3-numpy is not installed"; exit 77; }
rm -rf "$3" && mkdir -p "$3"
exec /usr/bin/python3 "$here/../../scripts/reliability_sweep.py" --geotext "$1" --checker "$2" \
  --count "${5:-30}" --seed 7 --jobs 2 --max-faces 150000 --min-valid 0.85 --timeout "${4:-60}" \
  --out-dir "$3" --json "$3/summary.json"
