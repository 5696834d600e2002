#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# docs/architecture.md matches the tree:
#  1. every folder of the layout block (the ``` block under "## Layout") exists,
#     and every folder of the tree down to core/*, ui/*, app/* and the top level
#     is in the block (build folders and hidden ones aside);
#  2. every file the document names in backquotes (a path such as
#     `core/rig/stiff_solver.cpp`, or a bare name such as `plot_panel.hpp`)
#     is in the repository; the section on other projects' code is left out.
# Prints each mismatch and exits 1.
set -euo pipefail
cd "${1:-$(dirname "$0")/..}"
doc=docs/architecture.md
status=0
fail() {
  echo "$doc: $*"
  status=1
}

# --- 1. the layout block against the tree -----------------------------------
layout=$(awk '/^## Layout/{on=1; next} on && /^```/{n++; if (n == 2) exit; next} on && n == 1' "$doc")
[ -n "$layout" ] || fail "no layout block under '## Layout'"
# folders of the block: an indented name ending in '/', its parent the last
# folder at a smaller indent
declare -A named
declare -a stack
while IFS= read -r line; do
  [[ "$line" =~ ^(\ *)([A-Za-z0-9_.-]+/)\  ]] || [[ "$line" =~ ^(\ *)([A-Za-z0-9_.-]+/)$ ]] || continue
  depth=$((${#BASH_REMATCH[1]} / 2))
  stack[depth]=${BASH_REMATCH[2]}
  path=""
  for ((i = 0; i <= depth; i++)); do path+=${stack[i]}; done
  named[${path%/}]=1
done <<<"$layout"
for d in "${!named[@]}"; do
  [ -d "$d" ] || fail "the layout names $d/, which is not in the tree"
done
checked_dirs=0
while IFS= read -r d; do
  checked_dirs=$((checked_dirs + 1))
  [ -n "${named[$d]:-}" ] || fail "$d/ is in the tree but not in the layout"
done < <({
  find . -mindepth 1 -maxdepth 1 -type d ! -name '.*' ! -name 'build*' -printf '%P\n'
  find core ui app -mindepth 1 -maxdepth 1 -type d -printf '%p\n'
} | sort)

# --- 2. files named in backquotes -------------------------------------------
checked_files=0
while IFS= read -r ref; do
  checked_files=$((checked_files + 1))
  if [[ "$ref" == */* ]]; then
    [ -e "$ref" ] || fail "names \`$ref\`, which is not in the repository"
  else
    [ -n "$(find . -path ./build -prune -o -path './build-*' -prune -o -name "$ref" -print -quit)" ] ||
      fail "names \`$ref\`, which is not in the repository"
  fi
done < <(sed '/^## Codebases worth learning from/,/^## /{/^## Codebases/d;/^## /!d}' "$doc" |
  grep -oP '`\K[\w./-]+\.(hpp|cpp|h|c|md|sh|json|txt|qrc|ts)(?=`)' | sort -u)

echo "check-architecture: ${#named[@]} layout folders, $checked_dirs tree folders, $checked_files file names checked"
exit $status
