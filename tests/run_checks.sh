#!/bin/sh
# Runs the parts of make check one after another, whatever each one does, and ends with one line
# that counts what passed, failed and was skipped (a part that skips says why, through
# tests/skip.sh). Exits non-zero if any part failed.
# Usage: run_checks.sh MAKE BUILD_DIR PART...
make=$1; build=$2; shift 2
rm -rf "$build/check"; mkdir -p "$build/check"
passed=0; failed=0; failures=
for part in "$@"; do
    echo "== $part"
    start=$(date +%s)
    if $make --no-print-directory "$part"; then
        if [ ! -f "$build/check/$part.skipped" ]; then passed=$((passed + 1)); fi
        echo "   $part: done in $(( $(date +%s) - start )) s"
    else
        failed=$((failed + 1)); failures="$failures $part"
        echo "   $part: FAILED after $(( $(date +%s) - start )) s"
    fi
done
# Skipped: whole parts that could not run, and pieces inside a part that passed otherwise.
skipped=0
for f in "$build"/check/*.skipped; do
    [ -f "$f" ] || continue
    skipped=$((skipped + 1)); echo "   skipped $(basename "$f" .skipped): $(cat "$f")"
done
[ -z "$failures" ] || echo "   failed:$failures"
echo "check: $passed passed, $failed failed, $skipped skipped"
[ "$failed" -eq 0 ]
