#!/bin/sh
# What make check needs, from the project's own list (.ci/packages). As root on Debian the missing
# packages are installed with apt-get; elsewhere the missing ones are named: CMocka is required,
# and without the others the parts that need them are skipped, saying so.
# Usage: deps.sh PACKAGE_LIST
list=$1
pkgs=$(grep -v '^#' "$list" | tr -s ' \n' ' ')
missing=
if command -v dpkg-query >/dev/null 2>&1; then
    for p in $pkgs; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing="$missing $p"
    done
fi
if [ -n "$missing" ] && [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
    echo "deps: installing with apt-get:$missing"
    apt-get update -q >/dev/null && DEBIAN_FRONTEND=noninteractive apt-get install -y -q $missing >/dev/null ||
        { echo "deps: apt-get could not install:$missing"; exit 1; }
    missing=
fi
[ -z "$missing" ] || echo "deps: not installed:$missing (as root on Debian, make check installs them); the parts that need them are skipped"
if ! command -v pkg-config >/dev/null 2>&1 || ! pkg-config --exists cmocka; then
    echo "deps: CMocka is needed for the tests and was not found with pkg-config."
    echo "      On Debian/Ubuntu: sudo apt-get install libcmocka-dev pkg-config"
    exit 1
fi
exit 0
