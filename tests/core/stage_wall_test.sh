#!/bin/bash
# The wall around core (docs/ARCHITECTURE.md, "The parts"): fails if any file under core/
# includes a GL, GLFW, glad, epoxy or ImGui header, if core/CMakeLists.txt names such a
# target, or if a stage includes a header of a stage listed after it in that section's
# order (base, mesh, geodesic, ...), or reaches into editor/ or tests/. The order is read from
# ARCHITECTURE.md itself, and every folder of core must be listed there.
# Usage: stage_wall_test.sh SOURCE_DIR
set -u
src=${1:?usage: stage_wall_test.sh SOURCE_DIR}
arch="$src/docs/ARCHITECTURE.md"
fail=0

# Stage order: the "  name/" lines of the core block in "The parts".
mapfile -t stages < <(awk '
  /^## The parts/ { in_parts = 1; next }
  in_parts && /^## / { exit }
  in_parts && /^core\// { in_core = 1; next }
  in_core && /^[a-z]/ { exit }
  in_core && match($0, /^  [a-z]+\//) { print substr($0, 3, RLENGTH - 3) }
' "$arch")
if [ ${#stages[@]} -lt 2 ]; then
  echo "could not read the stage order from $arch (\"The parts\")"
  exit 1
fi
declare -A rank
for i in "${!stages[@]}"; do rank[${stages[$i]}]=$i; done

for dir in "$src"/core/*/; do
  s=$(basename "$dir")
  if [ -z "${rank[$s]+x}" ]; then
    echo "core/$s is not listed in $arch \"The parts\""
    fail=1
  fi
done

# No GL, GLFW, glad, epoxy or ImGui header anywhere in core.
while IFS= read -r hit; do
  echo "GUI header in core: ${hit#"$src"/}"
  fail=1
done < <(grep -rnE '^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]([^>"]*/)?(GL/|GLFW/|glad|epoxy|[^>"]*imgui)' \
           -i "$src/core")
while IFS= read -r hit; do
  echo "GUI library in core/CMakeLists.txt: $hit"
  fail=1
done < <(grep -nEi 'imgui|glfw|glad|epoxy|OpenGL' "$src/core/CMakeLists.txt" | grep -vE '^[0-9]+:[[:space:]]*#')

# Nothing in core reaches into the executable, the tests, or by a relative path.
while IFS= read -r hit; do
  echo "core includes outside core/<stage>/: ${hit#"$src"/}"
  fail=1
done < <(grep -rnE '^[[:space:]]*#[[:space:]]*include[[:space:]]*"(editor/|tests/|\.\./)' "$src/core")

# A stage includes only itself and the stages listed before it.
for s in "${stages[@]}"; do
  [ -d "$src/core/$s" ] || continue
  while IFS= read -r hit; do
    t=$(sed -E 's|.*#[[:space:]]*include[[:space:]]*[<"]core/([a-z_]+)/.*|\1|' <<<"$hit")
    if [ -z "${rank[$t]+x}" ]; then
      echo "include of an unknown stage core/$t: ${hit#"$src"/}"
      fail=1
    elif [ "${rank[$t]}" -gt "${rank[$s]}" ]; then
      echo "core/$s includes core/$t, a later stage: ${hit#"$src"/}"
      fail=1
    fi
  done < <(grep -rnE '^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]core/[a-z_]+/' "$src/core/$s")
done

if [ $fail -eq 0 ]; then
  echo "core: ${#stages[@]} stages in order (${stages[*]}), no GUI header"
fi
exit $fail
