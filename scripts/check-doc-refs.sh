#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Every Markdown file the sources name must be in the repository: a path
# (docs/training.md) relative to the top folder, or a bare name (training.md)
# in docs/ or at the top. Prints each one that is not and exits 1.
set -euo pipefail
cd "${1:-$(dirname "$0")/..}"
status=0
checked=0
while IFS= read -r file; do
  while IFS= read -r ref; do
    checked=$((checked + 1))
    # a path relative to the top folder (a leading / as after SOURCE_DIR), or a bare
    # name or an installed copy (/usr/share/doc/hydrocast/README.md) of a file in docs/ or at the top
    [ -f "${ref#/}" ] && continue
    base=${ref##*/}
    if [[ "$ref" != */* || "$ref" == */share/doc/* ]]; then
      { [ -f "docs/$base" ] || [ -f "$base" ]; } && continue
    fi
    echo "$file: cites $ref, which is not in the repository"
    status=1
  done < <(grep -ohP '(?<![\w./-])[\w./-]*\w\.md\b' "$file" | sort -u)
done < <(find core ui app tests cmake scripts -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \
           -o -name '*.in' -o -name '*.sh' -o -name 'CMakeLists.txt' -o -name '*.cmake' \) | sort)
echo "check-doc-refs: $checked references checked"
exit $status
