#!/usr/bin/env bash
# Memory safety of the ABI (issue 5, item 3): the lifecycle with bad calls
# (tests/valgrind_lifecycle.rs, both models) under valgrind memcheck. Invalid reads or writes,
# uses of uninitialised values and definite or indirect leaks fail the run (exit code 1).
# Installs valgrind through apt-get when it is missing. Usage: scripts/valgrind.sh
set -euo pipefail
cd "$(dirname "$0")/.."
CARGO=${CARGO:-cargo}
if ! command -v valgrind >/dev/null; then
    echo "valgrind.sh: installing valgrind"
    (apt-get update && apt-get install -y valgrind) >/dev/null || sudo sh -c 'apt-get update && apt-get install -y valgrind' >/dev/null
fi
$CARGO build --release --lib
# the test binary, built without running it
bin=$($CARGO test --release --test valgrind_lifecycle --no-run --message-format=json 2>/dev/null \
    | sed -n 's/.*"executable":"\([^"]*valgrind_lifecycle[^"]*\)".*/\1/p' | tail -1)
test -x "$bin" || { echo "valgrind.sh: no test binary"; exit 2; }
# One test thread: no harness threads racing. Rust's std keeps a few thread-locals and the
# libloading handle alive until exit ("still reachable"); only definite/indirect leaks count.
CABLEROBOT_SO="$PWD/target/release/libcablerobot.so" RUST_TEST_THREADS=1 \
valgrind --tool=memcheck --error-exitcode=1 --leak-check=full \
    --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect \
    --track-origins=yes -q \
    "$bin" --ignored --test-threads=1
echo "valgrind.sh: memcheck clean"
