#!/usr/bin/env bash
# The test counts of docs/testing.md, from the harness's own lists (`cargo test -- --list`,
# release profile: the same tests as the quick tier's dev profile) and pytest's collection:
#   scripts/count-tests.sh
# Ignored tests are the long studies (run by `make test`) and the child-process helpers (run
# by their parent tests; `make test-rust` skips them, CHILD_TESTS in the Makefile).
set -euo pipefail
cd "$(dirname "$0")/.."
list() { cargo test --locked --release --quiet "$@" 2>/dev/null | grep -c ': test$' || true; }
all=$(list -- --list --include-ignored)
ignored=$(list -- --list --ignored)
children=$(make -s -f - print <<'MK'
include Makefile
print: ; @echo $(words $(CHILD_TESTS))
MK
)
long=$((ignored - children))
echo "quick tier (cargo test): $((all - ignored)) tests run, $ignored ignored ($long long studies, $children child-process helpers)"
echo "full tier, Rust (make test-rust): $((all - children)) tests run (the long studies included), $children child-process helpers skipped"
if [ -x .venv/bin/python ]; then
    collected() { .venv/bin/python -m pytest --collect-only -q "$@" 2>&1 | tail -n 1; }
    echo "full tier, host (make test-host): $(collected tests/host tests/ops)"
    echo "full tier, platforms (make test-platforms, needs make venv-build): $(collected tests/platforms)"
else
    echo "full tier, host and platforms: no .venv (make venv) to collect them with"
fi
