#!/usr/bin/env bash
# Instructions per simulated ms with the set-up amortized: the full runs of the core and C ABI
# benchmarks (5 runs of 20 s simulated per case, BENCH_MODE=case) under callgrind, the total
# over the 100 s simulated. scripts/bench-instructions.sh counts the 2 s quick pass instead,
# whose figures carry the set-up (the tables, the spectrum) of one run.
#   scripts/bench-setup-amortized.sh [TREE]   # TREE: a source tree (default: this checkout)
#   QUICK=1 scripts/bench-setup-amortized.sh [TREE]   # the 2 s quick pass instead (set-up in)
#   CASES="paper-rk4 ..." ABI_CASES="1khz-rk4 ..."   # fewer cases (defaults below)
# Each case runs in TREE's own build (TREE/target), so a release tree extracted by
# scripts/bench-release.sh is measured with its own code and benchmarks.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
tree=$(cd "${1:-$here}" && pwd)
command -v valgrind >/dev/null || { echo "valgrind is not installed" >&2; exit 1; }
command -v jq >/dev/null || { echo "jq is not installed" >&2; exit 1; }
cd "$tree"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# the benchmark binary of `bench` built in this tree (cargo's own report of its path)
bench_exe() {
    cargo bench --locked --bench "$1" --no-run --message-format=json 2>"$out/build.log" |
        jq -r --arg n "$1" 'select(.reason == "compiler-artifact" and .target.name == $n
            and (.target.kind | index("bench")) and .executable != null) | .executable' ||
        { echo "could not build the $1 benchmark in $tree:" >&2; tail -20 "$out/build.log" >&2; exit 1; }
}
core=$(bench_exe core)
abi=$(bench_exe abi)
[ -n "$core" ] && [ -n "$abi" ] || { echo "could not build the benchmarks in $tree" >&2; exit 1; }
cargo build --locked --release --lib >/dev/null 2>&1
if [ -n "${QUICK:-}" ]; then quick=(BENCH_QUICK=1); ms=2000; what="2 s quick pass, set-up included"
else quick=(); ms=100000; what="5 x 20 s, set-up amortized"; fi
echo "$(git -C "$tree" rev-parse --short HEAD 2>/dev/null || basename "$tree"): k instructions per simulated ms ($what)"
count() { # label, then the command's environment and binary
    local label=$1; shift
    env "${quick[@]}" "$@" >/dev/null 2>"$out/log" ||
        { echo "$label: the benchmark failed" >&2; cat "$out/log" >&2; exit 1; }
    awk -v l="$label" -v n=$ms '/Collected :/ { printf "  %-24s %7.2f\n", l, $4 / n / 1000 }' "$out/log"
}
for mode in ${CASES:-paper-rk4 paper-default sea4-rk4 sea4-default sampled-rk4 sampled-default}; do
    count "core, $mode" BENCH_MODE="$mode" valgrind --tool=callgrind --callgrind-out-file=/dev/null "$core"
done
for mode in ${ABI_CASES:-10ms-bs32 1khz-rk4}; do
    count "abi, $mode" BENCH_MODE="$mode" BENCH_SIDE=abi valgrind --tool=callgrind \
        --callgrind-out-file=/dev/null "$abi"
done
