#!/bin/sh
# Marks a part of make check as skipped, with its reason: the closing line counts it as skipped,
# never as passed. Usage: skip.sh BUILD_DIR NAME REASON...
dir=$1; name=$2; shift 2
mkdir -p "$dir/check"
printf '%s\n' "$*" > "$dir/check/$name.skipped"
echo "$name: SKIPPED: $*"
