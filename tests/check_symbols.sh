#!/bin/sh
# The shared library exports exactly the functions its public headers declare with WISE_API,
# all under the WISE_0 version node: nothing is exported by accident.
# Usage: check_symbols.sh LIBRARY HEADER_DIR
set -eu
lib=$1; hdr=$2
tmp=${TMPDIR:-/tmp}/wise-symbols.$$
trap 'rm -f "$tmp".*' EXIT
nm -D --defined-only "$lib" | awk '$2 ~ /^[TDBR]$/ {print $3}' | sed 's/@.*//' | sort -u > "$tmp.exported"
cat "$hdr"/*.h | tr '\n' ' ' | sed 's/;/;\n/g' | grep 'WISE_API' |
    sed -n 's/.*[ *]\(wise_[a-z0-9_]*\) *(.*/\1/p' | sort -u > "$tmp.declared"
if ! cmp -s "$tmp.exported" "$tmp.declared"; then
    echo "symbols-check: exported symbols differ from the WISE_API declarations:"
    diff "$tmp.declared" "$tmp.exported" | sed -n 's/^> /  exported, not declared: /p; s/^< /  declared, not exported: /p'
    exit 1
fi
if objdump -T "$lib" | awk '$2 ~ /g/ && $NF ~ /^wise_/' | grep -qv 'WISE_0'; then
    echo "symbols-check: a symbol is outside the WISE_0 version node"; exit 1
fi
echo "symbols-check: $(wc -l < "$tmp.exported") exported symbols, all declared WISE_API in $hdr"
