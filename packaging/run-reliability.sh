#!/usr/bin/env bash
# The long reliability checks of docs/reliability.md: every libFuzzer target for a while from its
# seed corpus, the whole suite under ASan + UBSan, and the worker-thread and io tests under TSan.
# Usage: packaging/run-reliability.sh [SECONDS_PER_FUZZ_TARGET]   (default 30)
set -euo pipefail
cd "$(dirname "$0")/.."
bash packaging/install-deps.sh
seconds="${1:-30}"
echo "== fuzz: every libFuzzer target for ${seconds} s from its seed corpus"
bash tests/fuzz/run-fuzzers.sh "$seconds"
echo "== ASan + UBSan: the whole suite"
bash tests/reliability/sanitizers/run-sanitizers.sh asan
echo "== TSan: worker-thread and io tests"
bash tests/reliability/sanitizers/run-sanitizers.sh tsan
