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
# Usage: scripts/run_benchmarks.sh [--paper-only] [--quick] [paper_bench options...]
#   --paper-only   skip the Google Benchmark programs
#   --quick        small models only (a smoke run, minutes less; not for the record)
# Other options go to paper_bench (see build-bench/bench/paper_bench --help).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${GEOTEXT_BENCH_BUILD_DIR:-build-bench}
out=docs/benchmarks
command_line="scripts/run_benchmarks.sh${*:+ $*}"

paper_only=0
paper_args=()
for a in "$@"; do
  if [ "$a" = "--paper-only" ]; then paper_only=1; else paper_args+=("$a"); fi
done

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
{
  echo "# $command_line at $(date -u '+%Y-%m-%d %H:%M UTC'), commit $commit"
  "$build/bench/paper_bench" --out "$out" --doc docs/BENCHMARKS.md \
    --command "$command_line" --commit "$commit" "${paper_args[@]}"
  gnuplot "$out/scaling.gp"
  echo "wrote $out/scaling.png"
  for name in "${gbench[@]}"; do
    echo "# $name"
    "$build/bench/$name" --benchmark_out="$out/$name.json" --benchmark_out_format=json
  done
} 2>&1 | tee "$out/run.log"
