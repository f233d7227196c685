#!/usr/bin/env bash
# The tools `make fmu` needs beyond cargo: Rust's std for x86_64-pc-windows-gnu (rustup) and
# Debian's mingw-w64 gcc (the Windows DLL's linker). With --wine also Debian's wine64 (8.0),
# which tests/platforms runs the Windows test host under. Installs only what is missing,
# non-interactively, through apt-get (64-bit packages only: no i386 architecture needed).
# Usage: scripts/cross-tools.sh [--wine]
set -euo pipefail
WIN_TARGET=x86_64-pc-windows-gnu
if ! rustup target list --installed | grep -qx "$WIN_TARGET"; then
    echo "cross-tools.sh: adding the Rust target $WIN_TARGET"
    rustup target add "$WIN_TARGET"
fi
pkgs=()
command -v x86_64-w64-mingw32-gcc >/dev/null || pkgs+=(gcc-mingw-w64-x86-64)
if [ "${1:-}" = "--wine" ]; then
    test -x /usr/lib/wine/wine64 || command -v wine64 >/dev/null || pkgs+=(wine64)
fi
if [ ${#pkgs[@]} -gt 0 ]; then
    echo "cross-tools.sh: installing ${pkgs[*]}"
    install="apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends ${pkgs[*]}"
    if [ "$(id -u)" = 0 ]; then sh -c "$install" >/dev/null; else sudo sh -c "$install" >/dev/null; fi
fi
