#!/bin/sh
# Builds a program against an installed copy of libwise using nothing but pkg-config, then runs
# it against that copy. Usage: check_install.sh STAGE PREFIX SOURCE OUTPUT
set -eu
stage=$1; prefix=$2; src=$3; out=$4
export PKG_CONFIG_SYSROOT_DIR="$stage"
export PKG_CONFIG_PATH="$stage$prefix/lib/pkgconfig"
export PKG_CONFIG_LIBDIR="$PKG_CONFIG_PATH"
flags=$(pkg-config --cflags --libs wise)
version=$(pkg-config --modversion wise)
${CC:-cc} -std=c11 -Wall -Werror "$src" $flags -o "$out"
if readelf -d "$out" | grep -q 'libwise.so.0'; then :; else
    echo "install-check: the program is not linked against libwise.so.0"; exit 1
fi
LD_LIBRARY_PATH="$stage$prefix/lib" "$out" > "$out.log"
echo "install-check: pkg-config wise $version -> '$flags'; the example ran: $(cat "$out.log")"
