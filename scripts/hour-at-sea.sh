#!/usr/bin/env bash
# An hour of sea state 4 in cablesim, outputs every 0.5 s: the wall time of the default
# error-controlled method and of the fixed 1 ms RK4, and their ratio (docs/performance.md).
# Wall times on a shared machine move with its load; the load average is printed beside them.
#   scripts/hour-at-sea.sh [RUNS]   # RUNS pairs (default 3), medians
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-3}
cargo build --locked --release --bin cablesim >/dev/null 2>&1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
hour() { sed -e 's/^stop_time = .*/stop_time = 3600.0/' -e 's/^output_interval = .*/output_interval = 0.5/' \
    fixtures/sea-state-4.toml; }
hour > "$dir/default.toml"
hour | sed 's/^\[params\]$/[params]\n"solver.method" = 0/' > "$dir/rk4.toml"
wall() { # seconds of one cablesim run of scenario $1
    local t0 t1
    t0=$(date +%s.%N)
    target/release/cablesim run --scenario "$1" --out "$dir/out" >/dev/null
    t1=$(date +%s.%N)
    echo "$t1 - $t0" | bc -l
}
median() { sort -g | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'; }
: > "$dir/d"; : > "$dir/r"; : > "$dir/q"
for _ in $(seq "$runs"); do
    d=$(wall "$dir/default.toml"); r=$(wall "$dir/rk4.toml")
    echo "$d" >> "$dir/d"; echo "$r" >> "$dir/r"; echo "$d / $r" | bc -l >> "$dir/q"
done
printf 'an hour of sea state 4, outputs every 0.5 s (medians of %d pairs, load average %s):\n' \
    "$runs" "$(cut -d' ' -f1 /proc/loadavg)"
printf '  default (BS 3(2), 1e-6): %.1f s\n  fixed RK4 1 ms:          %.1f s\n  ratio (median of pairs): %.3f\n' \
    "$(median < "$dir/d")" "$(median < "$dir/r")" "$(median < "$dir/q")"
