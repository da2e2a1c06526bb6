#!/usr/bin/env bash
# `make demo` builds only the c2f executable it runs, not the tests and benchmarks (issue 18):
# its dry run holds exactly one build command, and that command builds --target c2f.
# Usage: check_demo_target.sh REPO_ROOT
set -euo pipefail
cd "$1"
builds=$(make -n demo | grep -E '^cmake --build' || true)
if [ "$(grep -c . <<<"$builds")" -ne 1 ] || ! grep -qE -- '--target c2f$' <<<"$builds"; then
  echo "make demo: expected one build command, for --target c2f; the dry run gives:" >&2
  echo "${builds:-(none)}" >&2
  exit 1
fi
echo "make demo builds: $builds"
