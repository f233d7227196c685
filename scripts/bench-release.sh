#!/usr/bin/env bash
# The instruction counts of a release, measured on this machine beside the current code: the
# "at 0.1.0" figures of docs/performance.md. Extracts the release's tree (git archive, nothing
# in this checkout changes) into $RELEASE_TREES/REV (default /tmp/cablerobot-release-trees:
# outside this workspace, which cargo would otherwise take it for part of), builds it there,
# and counts both the
# 2 s quick pass (set-up included, as scripts/bench-instructions.sh counts) and the full runs
# with the set-up amortized (scripts/bench-setup-amortized.sh), the release's and this tree's.
#   scripts/bench-release.sh [REV]     # default v0.1.0; any commit works (earlier figures)
#   ONLY_REV=1 scripts/bench-release.sh REV   # REV alone, without this tree beside it
# The tag v0.1.0 is commit 4e5b907 (CHANGELOG.md); where the tag is missing, that commit.
set -euo pipefail
cd "$(dirname "$0")/.."
rev=${1:-v0.1.0}
if ! git rev-parse -q --verify "$rev^{commit}" >/dev/null; then
    [ "$rev" = v0.1.0 ] || { echo "no commit $rev" >&2; exit 1; }
    echo "(tag v0.1.0 missing here: its commit 4e5b907, CHANGELOG.md)"
    rev=4e5b907
fi
tree=${RELEASE_TREES:-${TMPDIR:-/tmp}/cablerobot-release-trees}/$rev
if [ ! -f "$tree/Cargo.toml" ]; then
    mkdir -p "$tree"
    git archive "$rev" | tar -x -C "$tree"
fi
# the registry crates are the same builds: seed the release tree's target with this one's
[ -d "$tree/target" ] || { [ -d target/release ] && mkdir -p "$tree/target" && cp -a target/release "$tree/target/"; } || true
for q in 1 ""; do
    QUICK=$q scripts/bench-setup-amortized.sh "$tree"
    [ -n "${ONLY_REV:-}" ] || QUICK=$q scripts/bench-setup-amortized.sh .
done
