#!/usr/bin/env bash
# `cablesim reach` along a moving task against `cablesim run` on the same scenario file
# (docs/performance.md, "Reach along a task"): the crane-top design
# (fixtures/container-crane-top.toml) on the study's task (hold 2 m over a deck 30 m abeam for
# 60 s, lower in 18.75 s, land; the scenario tests/reach_task.rs builds), waves from 90 degrees,
# Tp 10.9 s, seed 1, 300 s at 0.1 s (3001 samples), in two configurations: Hs 2 m with ideal
# drives (`winch.model` = 0) and Hs 1 m with the preset's drives (`winch.model` = 1; at Hs 2 m
# they lose control within a minute). After a warm-up, RUNS pairs in turn, reach then run, each
# timed as a whole process (python3: the wall clock around it, its CPU time from wait4); prints
# the medians of CPU (user + sys) and wall time and the median of the ratio reach / run pair by
# pair, then reach's instruction count under callgrind (deterministic) when valgrind is
# installed.
#   scripts/bench-reach.sh            # RUNS=11
#   RUNS=21 scripts/bench-reach.sh
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${RUNS:-11}
cargo build --locked --release --bin cablesim >/dev/null 2>&1
bin=target/release/cablesim
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

# the scenario of tests/reach_task.rs's `task_on`: FIXTURE HS TP HEADING_DEG SEED STOP DRIVES
scenario() {
    awk -v hs="$2" -v tp="$3" -v hd="$4" -v seed="$5" -v stop="$6" -v drives="$7" '
    BEGIN { print "design_sea = \"motion\""; skip = 0 }
    /^\[/ { skip = ($0 == "[targets]") }
    {
      if (skip || $0 ~ /^"sea\./ || $0 ~ /^"initial\./ || $0 ~ /^"winch\.model"/) next
      split($0, kv, " = "); k = kv[1]
      if (k == "stop_time") $0 = "stop_time = " stop
      else if (k == "output_interval") $0 = "output_interval = 0.1"
      else if (k == "hs") $0 = "hs = " hs
      else if (k == "tp") $0 = "tp = " tp
      else if (k == "heading") $0 = sprintf("heading = %.17g", hd * atan2(0, -1) / 180)
      else if (k == "seed") $0 = "seed = " seed
      print
      if ($0 == "[params]") print "\"winch.model\" = " drives
    }
    END {
      print ""; print "[receiver]"; print "north = 0.0"; print "east = 30.0"
      print "heading = 0.0"; print "deck = [0.0, -8.0, -8.0]"; print ""
      print "[landing]"; print "height = 2.0"; print "hold = 60.0"; print "lowering = 18.75"
    }' "$1"
}

# RUNS pairs after a warm-up, reach and run in turn, each process timed on its own: the wall
# clock around it and its CPU time (user + sys) from the kernel's accounting (wait4)
pairs() {
    python3 - "$runs" "$@" <<'PY'
import os, statistics, subprocess, sys, time
runs, cmds = int(sys.argv[1]), sys.argv[2:]
split = cmds.index("--")
cmds = [cmds[:split], cmds[split + 1:]]
def once(cmd):
    t = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, _, ru = os.wait4(p.pid, 0)
    return ru.ru_utime + ru.ru_stime, time.perf_counter() - t
for c in cmds:
    once(c)
rows = [once(cmds[0]) + once(cmds[1]) for _ in range(runs)]
med = lambda f: statistics.median(f(r) for r in rows)
print(*(f"{med(lambda r, i=i: r[i]):.4f}" for i in range(4)),
      f"{med(lambda r: r[0] / r[2]):.4f}", f"{med(lambda r: r[1] / r[3]):.4f}")
PY
}

for case in "ideal 2.0 0" "drives 1.0 1"; do
    set -- $case
    name=$1
    file="$dir/$name.toml"
    scenario fixtures/container-crane-top.toml "$2" 10.9 90 1 300.0 "$3" >"$file"
    reach=("$bin" reach --scenario "$file" --json)
    run=("$bin" run --scenario "$file" --out "$dir/out-$name")
    read -r rc rw uc uw qc qw < <(pairs "${reach[@]}" -- "${run[@]}")
    printf "%-6s (Hs %s m, winch.model %s): reach cpu %s s wall %s s; run cpu %s s wall %s s; reach / run cpu %s wall %s (medians of %d pairs)\n" \
        "$name" "$2" "$3" "$rc" "$rw" "$uc" "$uw" "$qc" "$qw" "$runs"
    if command -v valgrind >/dev/null; then
        valgrind --tool=callgrind --callgrind-out-file="$dir/callgrind.$name" "${reach[@]}" \
            >/dev/null 2>"$dir/valgrind.$name.log"
        total=$(grep -o 'Collected : [0-9]*' "$dir/valgrind.$name.log" | awk '{ print $3 }')
        echo "$name: cablesim reach, $total instructions (callgrind)"
    fi
done
