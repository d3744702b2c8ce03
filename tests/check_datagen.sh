#!/bin/sh
# The build-time generator refuses malformed data files with "FILE:LINE: reason", exits 1 and
# writes nothing; the shipped files pass. Usage: check_datagen.sh DATAGEN DATA_DIR
set -u
gen=$1; data=$2
dir=$(mktemp -d "${TMPDIR:-/tmp}/wise-datagen.XXXXXX")
trap 'rm -rf "$dir"' EXIT
head='#! kind: grid
#! rows: alpha [deg] extrapolate
#! columns: H [m] clamp
#! value: CL [1]
alpha,0,1'
fails=0
expect() { # name, expected message fragment, file body
    printf '%s\n' "$3" > "$dir/$1.csv"
    if "$gen" "$dir/out.c" "$data/aero_cd.csv" "$dir/$1.csv" 2> "$dir/err"; then
        echo "check-datagen: $1 was accepted"; fails=$((fails + 1)); return
    fi
    if ! grep -qF "$2" "$dir/err"; then
        echo "check-datagen: $1: expected '$2', got: $(cat "$dir/err")"; fails=$((fails + 1))
    fi
    if [ -e "$dir/out.c" ]; then echo "check-datagen: $1 left an output file"; fails=$((fails + 1)); fi
}
expect ragged "$dir/ragged.csv:7: the row has 2 cells but the header has 3" "$head
0,1,2
1,2"
expect decreasing "$dir/decreasing.csv:7: the row axis is not strictly increasing" "$head
2,1,2
1,2,3"
expect nan "$dir/nan.csv:7: column 2 ('0'): 'nan' is not a finite number" "$head
0,1,2
1,nan,3"
expect unit "$dir/unit.csv: '#! rows:' has the unknown unit 'grad'" "#! kind: grid
#! rows: alpha [grad] extrapolate
#! columns: H [m] clamp
#! value: CL [1]
alpha,0,1
0,1,2
1,2,3"
expect nounit "$dir/nounit.csv: '#! value: CL' must read 'NAME [UNIT]'" "#! kind: grid
#! rows: alpha [deg] extrapolate
#! columns: H [m] clamp
#! value: CL
alpha,0,1
0,1,2
1,2,3"
expect record "$dir/record.csv:4: unknown unit 'stone'" "#! kind: records
name,value,unit
m,3200,kg
w,500,stone"
expect kind "$dir/kind.csv: '#! kind:' must be grid, columns or records" "a,b
1,2"
if ! "$gen" "$dir/ok.c" "$data"/*.csv 2> "$dir/err"; then
    echo "check-datagen: the shipped data failed: $(cat "$dir/err")"; fails=$((fails + 1))
fi
[ "$fails" -eq 0 ] || exit 1
echo "check-datagen: 7 malformed files refused with file, line and reason; the shipped data passes"
