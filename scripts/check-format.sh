#!/usr/bin/env bash
# Checks that every C++ source and header of the repository is formatted as .clang-format says,
# with `clang-format --dry-run -Werror` (Debian clang-format 14). Build folders (build*/) and the
# git directory are left out; every other folder is searched, so a new module is checked too.
# To fix the files it names: clang-format -i FILE... (or over the whole list: see below).
#
# Usage: scripts/check-format.sh [SOURCE_DIR]   (default: the repository holding this script)
#        scripts/check-format.sh --list [SOURCE_DIR]   prints the files it checks
# Exit: 0 all formatted; 1 some are not (clang-format names file, line and column);
#       2 clang-format is not installed.
set -euo pipefail
list=0
if [ "${1:-}" = "--list" ]; then
  list=1
  shift
fi
src=${1:-$(cd "$(dirname "$0")/.." && pwd)}
cd "$src"
mapfile -t files < <(find . \( -path ./.git -o -path './build*' \) -prune -o -type f \
  \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' -o -name '*.cc' \) -print | sed 's|^\./||' | LC_ALL=C sort)
if [ "$list" -eq 1 ]; then
  printf '%s\n' "${files[@]}"
  exit 0
fi
if ! command -v clang-format >/dev/null 2>&1; then
  echo "check-format: clang-format not found; install Debian package clang-format (scripts/install-deps.sh)" >&2
  exit 2
fi
if [ ! -f .clang-format ]; then
  echo "check-format: no .clang-format in $src" >&2
  exit 2
fi
bad=0
for f in "${files[@]}"; do
  if ! out=$(clang-format --dry-run -Werror --style=file "$f" 2>&1); then
    bad=$((bad + 1))
    if [ "$bad" -le 10 ]; then
      printf '%s\n' "$out" | head -n 20 >&2  # the first places of the first files, with file:line:column
    else
      echo "check-format: $f is not formatted" >&2
    fi
  fi
done
if [ "$bad" -gt 0 ]; then
  echo "check-format: $bad of ${#files[@]} C++ files are not formatted; run: clang-format -i" \
       "\$(scripts/check-format.sh --list)" >&2
  exit 1
fi
echo "check-format: ${#files[@]} C++ files formatted"
