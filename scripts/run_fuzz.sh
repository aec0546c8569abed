#!/usr/bin/env bash
# Fuzzes the model reader (fuzz/model_reader_fuzzer.cpp) with libFuzzer under
# AddressSanitizer and UndefinedBehaviorSanitizer, for a bounded time.
#
#   bash scripts/run_fuzz.sh [SECONDS] [LIBFUZZER_OPTION...]
#
# SECONDS defaults to 60 (-max_total_time). Further arguments go to the
# fuzzer, e.g. -jobs=2 or -seed=1. Installs clang-14, libfuzzer-14-dev and
# libclang-rt-14-dev if missing, configures build-fuzz/ with clang++-14
# (model layer and fuzzer only; the normal build stays gcc), seeds the corpus
# with every shipped model and the regression inputs in tests/model/fuzz/,
# and writes findings (crash-*, leak-*, timeout-*, oom-*) to
# build-fuzz/findings/. Exits non-zero when the fuzzer found something.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=${1:-60}
shift || true
[[ $seconds =~ ^[0-9]+$ ]] || { echo "usage: $0 [SECONDS] [LIBFUZZER_OPTION...]" >&2; exit 2; }

bash "$root/scripts/install_dependencies.sh" clang-14 libfuzzer-14-dev libclang-rt-14-dev

build=$root/build-fuzz
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DROTORDROP_BUILD_TESTS=OFF -DROTORDROP_BUILD_BENCHMARKS=OFF -DROTORDROP_BUILD_FUZZERS=ON >/dev/null
cmake --build "$build" --target model_reader_fuzzer -j2
fuzzer=$build/fuzz/model_reader_fuzzer

# The corpus persists across runs in build-fuzz/corpus; seeds are re-added.
corpus=$build/corpus
findings=$build/findings
mkdir -p "$corpus" "$findings"
while IFS= read -r -d '' seed; do
  cp "$seed" "$corpus/seed_$(basename "$(dirname "$seed")")_$(basename "$seed")"
done < <(find "$root/models" "$root/tests/model/fuzz" -type f -name '*.xml' -print0 2>/dev/null)

ROTORDROP_FUZZ_WRITE_DICT=$build/model.dict "$fuzzer"

# 64 kB holds the paper rig (4.6 kB) many times over; the reader's own
# limit (4 MiB) is tested in tests/model/FileLimitsTest.cpp.
ROTORDROP_FUZZ_INCLUDES=$root/models "$fuzzer" "$corpus" \
  -dict="$build/model.dict" -max_total_time="$seconds" -max_len=65536 -timeout=10 \
  -rss_limit_mb=2048 -artifact_prefix="$findings/" -print_final_stats=1 "$@"
