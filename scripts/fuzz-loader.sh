#!/usr/bin/env bash
# Fuzzes the behaviour-tree loader with libFuzzer (clang, address + undefined sanitizers).
#   scripts/fuzz-loader.sh [seconds]      (default 60)
# Builds build-fuzz/, copies the seed corpus tests/fuzz/corpus/ to build-fuzz/corpus/ (new
# inputs accumulate there, the seeds in git stay untouched) and writes crashes to
# build-fuzz/artifacts/. Exit status: libFuzzer's (non-zero on a crash, leak or timeout).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
build=build-fuzz
jobs="${JOBS:-2}"

if ! command -v clang++ >/dev/null 2>&1; then
  echo "fuzz-loader: clang++ is needed (apt-get install clang)" >&2
  exit 2
fi

flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DC2F_FUZZ=ON -DC2F_BUILD_BENCH=OFF -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
cmake --build "$build" --target loader_fuzzer -j "$jobs"

mkdir -p "$build/corpus" "$build/artifacts"
cp -n tests/fuzz/corpus/* "$build/corpus/" 2>/dev/null || true
exec "$build/tests/fuzz/loader_fuzzer" "$build/corpus" \
  -dict=tests/fuzz/xml.dict -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
  -artifact_prefix="$build/artifacts/" -print_final_stats=1
