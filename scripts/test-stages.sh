#!/usr/bin/env bash
# Runs the make targets given, in order, stopping at the first that fails, and prints how long
# each took (wall seconds) when it stops: `make test`'s breakdown by stage (docs/testing.md).
# The table is kept in target/test-stages.tsv.
set -uo pipefail
cd "$(dirname "$0")/.."
mkdir -p target
table=target/test-stages.tsv
printf 'stage\tseconds\tstatus\n' > "$table"
summary() {
    echo "make test, by stage (wall seconds):"
    column -t -s $'\t' "$table" 2>/dev/null || cat "$table"
}
total_start=$(date +%s.%N)
for stage in "$@"; do
    start=$(date +%s.%N)
    "${MAKE:-make}" --no-print-directory "$stage"
    rc=$?
    end=$(date +%s.%N)
    printf '%s\t%s\t%s\n' "$stage" "$(awk "BEGIN { printf \"%.0f\", $end - $start }")" \
        "$([ $rc -eq 0 ] && echo ok || echo "failed ($rc)")" >> "$table"
    if [ $rc -ne 0 ]; then
        summary
        exit $rc
    fi
done
printf '%s\t%s\t%s\n' "all" "$(awk "BEGIN { printf \"%.0f\", $(date +%s.%N) - $total_start }")" ok >> "$table"
summary
