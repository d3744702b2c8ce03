#!/bin/sh
# Prints emcc's EXPORTED_FUNCTIONS list: every function the public headers declare WISE_API (the
# same reading as tests/check_symbols.sh), and malloc and free for the JavaScript binding's buffers.
# Usage: wasm_exports.sh HEADER_DIR
cat "$1"/*.h | tr '\n' ' ' | sed 's/;/;\n/g' | grep 'WISE_API' |
    sed -n 's/.*[ *]\(wise_[a-z0-9_]*\) *(.*/"_\1",/p' | sort -u | tr -d '\n'
printf '"_malloc","_free"\n'
