#!/usr/bin/env bash
# The one benchmark command (docs/BENCHMARKS.md): builds Release in build-bench,
# runs the paper comparison (tests/bench/paper_bench.cpp: the paper's Tables 3-6 setups,
# the CGAL Boolean baseline, the far-component scaling series) and then every other
# Google Benchmark program in tests/bench, and writes
#   docs/benchmarks/results.json   every number, with machine, command and commit
#   docs/benchmarks/results.md     the tables (also spliced into docs/BENCHMARKS.md)
#   docs/benchmarks/scaling.png    stage time against face count, log-log (gnuplot)
#   docs/benchmarks/<name>.json    each Google Benchmark program's own JSON output
#   docs/benchmarks/run.log        what was printed
# Usage: scripts/run_benchmarks.sh [--paper-only] [--quick] [--allow-busy] [paper_bench options...]
#   --paper-only   skip the Google Benchmark programs
#   --quick        small models only (a smoke run, minutes less; not for the record)
#   --allow-busy   run even when something else is using the CPU (the tables are then marked)
# Other options go to paper_bench (see build-bench/bench/paper_bench --help).
#
# Wall-clock numbers mean something only on a quiet machine. Before the runs the CPU is
# sampled for a few seconds: when other processes use more than a tenth of a core the script
# refuses (exit 3), naming the busiest, unless --allow-busy. During the runs the CPU time of
# everything else is measured (all CPU time from /proc/stat minus this script's own children);
# above a tenth of a core on average, or with --allow-busy on a busy machine, the tables in
# docs/BENCHMARKS.md and results.md say so at their top ("Not for the record").
set -euo pipefail
cd "$(dirname "$0")/.."
build=${GEOTEXT_BENCH_BUILD_DIR:-build-bench}
out=docs/benchmarks
command_line="scripts/run_benchmarks.sh${*:+ $*}"

paper_only=0
allow_busy=0
paper_args=()
for a in "$@"; do
  case "$a" in
    --paper-only) paper_only=1 ;;
    --allow-busy) allow_busy=1 ;;
    *) paper_args+=("$a") ;;
  esac
done

# CPU ticks (USER_HZ) spent by every process, and by this script's finished children.
all_ticks() { awk '/^cpu /{print $2 + $3 + $4 + $7 + $8 + $9}' /proc/stat; }
own_ticks() { awk '{print $14 + $15 + $16 + $17}' "/proc/$$/stat"; }
hz=$(getconf CLK_TCK)
# Cores' worth of CPU used by others over $1 seconds of sampling, as "0.03".
busy_cores() {
  local a0 o0 a1 o1
  a0=$(all_ticks); o0=$(own_ticks)
  sleep "$1"
  a1=$(all_ticks); o1=$(own_ticks)
  awk -v d=$((a1 - a0 - (o1 - o0))) -v s="$1" -v hz="$hz" 'BEGIN{printf "%.2f", d / (s * hz)}'
}
over_a_tenth() { awk -v c="$1" 'BEGIN{exit !(c > 0.1)}'; }

gbench=()
if [ "$paper_only" = 0 ]; then
  for f in tests/bench/*_bench.cpp; do
    name=$(basename "$f" .cpp)
    [ "$name" = paper_bench ] || gbench+=("$name")
  done
fi

# Release, without -Werror: GCC 12 at -O3 reports false -Wrestrict/-Warray-bounds
# positives in libstdc++ that the test build (RelWithDebInfo, -Werror) does not see.
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DGEOTEXT_WERROR=OFF >/dev/null
cmake --build "$build" --target paper_bench "${gbench[@]}" -j"$(nproc)"

mkdir -p "$out"
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
if [ -n "$(git status --porcelain --untracked-files=no 2>/dev/null)" ]; then commit="$commit+modified"; fi

sleep 10  # let the build's own processes go
before=$(busy_cores 5)
note=""
if over_a_tenth "$before"; then
  busiest=$(ps -eo pcpu=,comm= --sort=-pcpu | head -n 3 | awk '{printf "%s%s (%s %%)", (NR > 1 ? ", " : ""), $2, $1}')
  if [ "$allow_busy" = 0 ]; then
    echo "run_benchmarks.sh: other processes use $before cores (busiest: $busiest): the numbers" >&2
    echo "would not be for the record. Rerun on a quiet machine, or pass --allow-busy to mark them." >&2
    exit 3
  fi
  note="other processes used $before cores just before the run (busiest: $busiest); run with --allow-busy"
fi

a0=$(all_ticks); o0=$(own_ticks); t0=$(date +%s)
{
  echo "# $command_line at $(date -u '+%Y-%m-%d %H:%M UTC'), commit $commit"
  echo "# load average before: $(cut -d' ' -f1-3 /proc/loadavg); other processes just before: $before cores"
  "$build/bench/paper_bench" --out "$out" --no-doc \
    --command "$command_line" --commit "$commit" "${paper_args[@]}"
  gnuplot "$out/scaling.gp"
  echo "wrote $out/scaling.png"
  for name in "${gbench[@]}"; do
    echo "# $name"
    "$build/bench/$name" --benchmark_out="$out/$name.json" --benchmark_out_format=json
  done
} 2>&1 | tee "$out/run.log"
a1=$(all_ticks); o1=$(own_ticks); t1=$(date +%s)
during=$(awk -v d=$((a1 - a0 - (o1 - o0))) -v s=$((t1 - t0 > 0 ? t1 - t0 : 1)) -v hz="$hz" \
  'BEGIN{printf "%.2f", d / (s * hz)}')
if over_a_tenth "$during"; then
  note="${note:+$note; }other processes used $during cores on average during the run"
fi
{
  echo "# load average after: $(cut -d' ' -f1-3 /proc/loadavg); other processes during the run: $during cores"
  # The documents are written last, marked when the machine was not quiet.
  "$build/bench/paper_bench" --from-json "$out/results.json" --out "$out" \
    --doc docs/BENCHMARKS.md --note "$note"
  if [ -n "$note" ]; then echo "# NOT FOR THE RECORD: $note"; fi
} 2>&1 | tee -a "$out/run.log"
