#!/bin/sh
# Compares the shared library's ABI with the committed baseline: added functions and members
# appended to size-prefixed structs pass; anything else (a removed symbol, a changed frozen
# type) fails. Usage: check_abi.sh LIBRARY BASELINE [SUPPRESSIONS]
set -u
lib=$1; base=$2; supp=${3:-}
if ! command -v abidiff >/dev/null 2>&1; then
    sh "$(dirname "$0")/skip.sh" "${BUILD:-build}" abi-check "abidiff not found (Debian: apt-get install abigail-tools)"; exit 0
fi
if [ ! -f "$base" ]; then
    echo "abi-check: no baseline at $base (make abi-baseline writes one)"; exit 1
fi
abidiff --no-added-syms ${supp:+--suppressions "$supp"} "$base" "$lib" > "${TMPDIR:-/tmp}/wise-abidiff.$$" 2>&1
rc=$?
if [ "$rc" -ne 0 ]; then
    cat "${TMPDIR:-/tmp}/wise-abidiff.$$"; rm -f "${TMPDIR:-/tmp}/wise-abidiff.$$"
    echo "abi-check: incompatible ABI change against $base (exit $rc): a new major version is needed"
    exit 1
fi
rm -f "${TMPDIR:-/tmp}/wise-abidiff.$$"
echo "abi-check: compatible with the baseline $base"
