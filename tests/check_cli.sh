#!/bin/sh
# The wise program as a user meets it: help, the main job, bad input with a clear message and a
# nonzero exit, and an existing output file never replaced without --force.
# Usage: check_cli.sh WISE
set -u
wise=$1
x3d_note=
dir=$(mktemp -d "${TMPDIR:-/tmp}/wise-cli.XXXXXX")
trap 'rm -rf "$dir"' EXIT
fails=0
# expect CODE PATTERN COMMAND...: the exit code and a fixed string in stdout+stderr
ran=0
expect() {
    code=$1; pat=$2; shift 2; ran=$((ran + 1))
    "$@" > "$dir/out" 2>&1; rc=$?
    if [ "$rc" -ne "$code" ]; then echo "check-cli: '$*' exited $rc, expected $code"; cat "$dir/out"; fails=$((fails + 1)); return; fi
    if ! grep -qF -- "$pat" "$dir/out"; then echo "check-cli: '$*' lacks '$pat':"; cat "$dir/out"; fails=$((fails + 1)); fi
}
expect 0 "commands:" "$wise" --help
expect 2 "usage: wise COMMAND" "$wise"
expect 2 "unknown command 'hover'" "$wise" hover
expect 2 "which flight?" "$wise" fly
expect 0 "landing-planing" "$wise" scenarios
expect 0 "[initial]" "$wise" show cruise
expect 2 "which shipped flight? (cruise, landing-planing" "$wise" show hovercraft
expect 0 "--controls udp:[HOST:]PORT" "$wise" fly --help
expect 2 "--controls wants udp:PORT or udp:HOST:PORT, not 'tcp:5501'" "$wise" fly cruise --controls tcp:5501
expect 2 "--fgfs wants HOST:PORT, not 'localhost'" "$wise" fly cruise --fgfs localhost
expect 2 "--origin wants LAT,LON,ELEV[,AZ]" "$wise" fly cruise --origin 95,0,0
expect 2 "outside 0.01 to 1000" "$wise" fly cruise --rate 0
expect 0 "flown: 0.500 s of simulated time" "$wise" fly cruise --end 0.5 --rate 50
expect 0 "turn-open-loop" "$wise" run --help
expect 0 "--turn-rate" "$wise" trim --help
expect 0 "wise modes" "$wise" modes --help
expect 0 "libwise" "$wise" version
expect 0 "alpha: -1.420 deg" "$wise" trim --speed 40 --height 1.7
# wise fmu: the archive written, never over a file without --force, bad options refused.
expect 0 "modelIdentifier wise8" "$wise" fmu --out "$dir/wise8.fmu"
expect 1 "exists; it is not replaced without --force" "$wise" fmu --out "$dir/wise8.fmu"
expect 0 "wrote" "$wise" fmu --out "$dir/wise8.fmu" --force --sea-level --thrust vp
expect 2 "which file? (--out FILE.fmu)" "$wise" fmu
expect 2 "ends in .fmu" "$wise" fmu --out "$dir/wise8.zip"
expect 2 "--thrust must be" "$wise" fmu --out "$dir/x.fmu" --thrust jet
expect 0 "the craft's 18 files in resources/craft/" "$wise" fmu --out "$dir/folder.fmu" --craft data/crafts/wise8
"$wise" craft new "$dir/far" > /dev/null && mkdir "$dir/far/tables" && mv "$dir/far/aero_cl.csv" "$dir/far/tables/" &&
  sed -i 's|^cl = aero_cl.csv|cl = tables/aero_cl.csv|' "$dir/far/craft.ini"
expect 0 "the craft's 18 files in resources/craft/" "$wise" fmu --out "$dir/far.fmu" --craft "$dir/far"
if command -v unzip > /dev/null 2>&1; then
  expect 0 "resources/craft/tables/aero_cl.csv" unzip -l "$dir/far.fmu"
  expect 0 "resources/craft/tables/" unzip -l "$dir/far.fmu"
fi
rm -f "$dir/far.fmu"
mv "$dir/far/tables/aero_cl.csv" "$dir/aero_cl.csv" && sed -i 's|^cl = tables/aero_cl.csv|cl = ../aero_cl.csv|' "$dir/far/craft.ini"
expect 2 "'cl' = '../aero_cl.csv': a file of the craft's folder, without '..'" "$wise" fmu --out "$dir/far.fmu" --craft "$dir/far"
sed -i 's|^mass = 3200 kg|mass = -1 kg|' "$dir/far/craft.ini"
expect 2 "craft.ini:18: the mass must be positive" "$wise" fmu --out "$dir/far.fmu" --craft "$dir/far"
[ ! -e "$dir/far.fmu" ] && [ ! -e "$dir/far.fmu.part" ] || { echo "check-cli: a refused wise fmu left a file"; fails=$((fails + 1)); }
# a craft's cruise is what trim, stability, aero and a start take when not told a speed or height
expect 0 "airspeed: 35.000 m/s" "$wise" trim --craft petrel
expect 0 "height: 0.6000 m" "$wise" trim --craft petrel
expect 0 "airspeed: 30.000 m/s" "$wise" trim --craft petrel --speed 30
expect 0 "V = 35 m/s, H = 0.6 m" "$wise" stability --craft petrel
"$wise" craft new "$dir/nocruise" --from petrel > /dev/null && sed -i '/^cruise_/d' "$dir/nocruise/craft.ini"
expect 2 "the craft gives no cruise ([craft] cruise_speed and cruise_height): give --speed and --height" "$wise" trim --craft "$dir/nocruise"
expect 0 "alpha: 4.369 deg" "$wise" trim --craft "$dir/nocruise" --speed 35 --height 0.6
expect 2 "give --speed and --height" "$wise" stability --craft "$dir/nocruise"
expect 1 "gives no cruise ([craft] cruise_speed): say the airspeed with --speed V" "$wise" aero "$dir/nocruise" --out "$dir/nocruise-tables"
printf '[craft]\nfile = nocruise\n[initial]\nkind = trim\n[run]\nend = 1\n' > "$dir/nocruise.scn"
expect 2 "the craft gives no cruise" "$wise" run "$dir/nocruise.scn" --out "$dir/nocruise.csv"
expect 0 "co-simulation FMU" "$wise" fmu --help
expect 0 "fgfs --fg-aircraft=" "$wise" fgfs-aircraft --help
expect 0 "fgfs-aircraft DIR" "$wise" --help
expect 0 "Models/wise8.ac (18 objects" "$wise" fgfs-aircraft "$dir/hangar"
expect 1 "exists; it is not replaced" "$wise" fgfs-aircraft "$dir/hangar"
expect 2 "--thrust must be" "$wise" fgfs-aircraft --thrust jet "$dir/hangar2"
# Savitsky's general case: one speed, a sweep, the limits named, bad options refused.
expect 0 "trim: 4.41" "$wise" planing --craft wise8 --speed 12.5
expect 1 "outside Savitsky's data: trim" "$wise" planing --mass 27216 --lcg 8.84 --vcg 0.61 --beam 4.267 --deadrise 10 --speed 6
expect 1 "lambda" "$wise" planing --craft wise8 --sweep 5:25:5
expect 0 "ITTC 1957" "$wise" planing --craft wise8 --speed 15 --friction ittc
expect 2 "--friction must be ittc or schoenherr, not 'blasius'" "$wise" planing --craft wise8 --friction blasius
expect 2 "--sweep must read V0:V1:DV" "$wise" planing --craft wise8 --sweep 5:1:1
# a DV below the speed's resolution: one row, not the same row forever; --speed's limits hold
expect 0 " 20.00  4.516" timeout 20 "$wise" planing --craft wise8 --sweep 20:20:1e-20
ran=$((ran + 1))
if [ "$(wc -l < "$dir/out")" -ne 2 ]; then echo "check-cli: planing --sweep 20:20:1e-20 did not print one row"; fails=$((fails + 1)); fi
expect 2 "gives more than 10001 rows" timeout 20 "$wise" planing --craft wise8 --sweep 20:21:1e-20
expect 2 "--sweep's speeds must lie within 0.1 to 200 m/s" "$wise" planing --craft wise8 --sweep 0.01:5:1
expect 2 "--sweep's speeds must lie within 0.1 to 200 m/s" "$wise" planing --craft wise8 --sweep 5:300:5
expect 2 "needs --mass, --lcg" "$wise" planing --speed 10
expect 2 "--speed and --sweep exclude each other" "$wise" planing --craft wise8 --speed 10 --sweep 5:25:5
expect 0 "general planing equilibrium" "$wise" planing --help
expect 0 "turn radius: 600.0 m" "$wise" trim --speed 40 --height 2 --turn-rate 3.82
expect 0 "Dutch roll" "$wise" modes
expect 0 "closed loop with the pilot" "$wise" modes --height 2 --pilot
if "$wise" modes --height 2 --pilot | sed -n '/closed loop/,$p' | grep -q 'x2 '; then echo "check-cli: the pilot's closed loop has an unstable root"; fails=$((fails + 1)); fi
expect 1 "no trim: no physical solution" "$wise" trim --speed 12
expect 1 "alpha is at its upper limit" "$wise" trim --speed 12
expect 1 "power is at its upper limit" "$wise" trim --speed 90 --height 1
expect 1 "power: 1.0000" "$wise" trim --speed 90 --height 1
expect 2 "--speed needs a number, not 'fast'" "$wise" trim --speed fast
expect 2 "outside 1 to 100" "$wise" trim --speed 500
expect 2 "unknown option '--colour'" "$wise" trim --colour red
expect 2 "exclude each other" "$wise" trim --bank 10 --rest
expect 2 "--thrust must be table, esdu or vp" "$wise" trim --thrust jet
expect 2 "which flight?" "$wise" run
expect 2 "wise trim: --rest floats the craft at rest: --speed does not apply" "$wise" trim --rest --speed 40
expect 2 "wise modes: --rest floats the craft at rest: --height does not apply" "$wise" modes --rest --height 2
expect 2 "wise trim: --speed needs a number" "$wise" trim --speed x
expect 2 "wise run: option '--out' is given twice" "$wise" run cruise --out a.csv --out b.csv
expect 0 "height: 0.0000 m" "$wise" trim --rest
if "$wise" trim --rest | grep -q -- '-0\.0*[^0-9.]'; then echo "check-cli: a negative zero is printed"; fails=$((fails + 1)); fi
if "$wise" modes --rest | grep -qE 'Dutch roll|spiral|roll subsidence'; then echo "check-cli: flight's lateral modes named at rest"; fails=$((fails + 1)); fi
expect 0 "lateral" "$wise" modes --rest
expect 0 "   neutral" "$wise" modes --rest
if "$wise" modes | grep -E '^(height|roll subsidence|spiral) ' | grep -qvE ' - +[0-9x]'; then echo "check-cli: a real root is given a period"; fails=$((fails + 1)); fi
expect 0 "end time: 2.00 s" "$wise" run cruise --set run.end=2
expect 0 "end time: 3.00 s" "$wise" run takeoff --set run.end=3 --set run.dt=0.002
# A flight that stops early says why: here the integration diverges (severe turbulence at dt 0.1)
expect 1 "wise run: the flight stopped: the integration diverged by step" "$wise" run cruise --set wind.speed=60 --set wind.turbulence=severe
expect 1 '"failure": "the integration diverged by step' "$wise" run cruise --set wind.speed=60 --set wind.turbulence=severe --json
expect 2 "--set run.dtt=1: unknown key 'dtt' in [run]" "$wise" run cruise --set run.dtt=1
expect 2 "--set schedule.rudder=step 0:0 1:40: 'rudder' = 40 deg at 1 s is beyond the craft's rudder limits (-25 to 25 deg)" "$wise" run cruise --set "schedule.rudder=step 0:0 1:40"
expect 2 "--set 'end=2' is not SECTION.KEY=VALUE" "$wise" run cruise --set end=2
# wise sweep: the same rows on 1 and 2 threads; an existing file kept; a bad study named by line;
# Ctrl-C keeps the rows, --resume finishes them into the same file a whole run writes
printf '[study]\nscenario = takeoff\nsampling = lhs\nruns = 300\nseed = 11\n[set]\ncraft.hydro = hull-table\ncraft.mass = ${m}\n[parameters]\nm = uniform 2900 3500\n' > "$dir/t.study"
expect 0 "runs: 300" "$wise" sweep "$dir/t.study" --out "$dir/s1.csv" --jobs 1
expect 0 "lift-off distance [m]" "$wise" sweep "$dir/t.study" --out "$dir/s2.csv" --jobs 2
if ! cmp -s "$dir/s1.csv" "$dir/s2.csv"; then echo "check-cli: wise sweep's rows differ on 1 and 2 threads"; fails=$((fails + 1)); fi
expect 2 "s1.csv exists; not replacing it" "$wise" sweep "$dir/t.study" --out "$dir/s1.csv"
printf '[study]\nscenario = takeoff\nruns = 3\n[set]\ncraft.mass = ${m}\n[parameters]\nm = uniform 2900 3500\n' > "$dir/bad.study"
expect 2 "bad.study:7: a distribution needs a seed" "$wise" sweep "$dir/bad.study" --out "$dir/bad.csv"
"$wise" sweep "$dir/t.study" --out "$dir/s3.csv" --jobs 1 > /dev/null 2>&1 &
sweep_pid=$!
sleep 0.7
kill -INT $sweep_pid
wait $sweep_pid; sweep_rc=$?
rows_kept=$(($(wc -l < "$dir/s3.csv") - 1))
expect 0 "after the rows already there" "$wise" sweep "$dir/t.study" --out "$dir/s3.csv" --resume --jobs 2
ran=$((ran + 1))
if command -v script >/dev/null 2>&1; then
    script -qc "'$wise' sweep '$dir/t.study' --out '$dir/s4.csv' --jobs 1" /dev/null > "$dir/sweeptty" 2>&1
    ran=$((ran + 1))
    if ! grep -q "wise sweep: [0-9]* of 300 runs, [0-9]* runs/s, [0-9]* s left" "$dir/sweeptty"; then
        echo "check-cli: wise sweep shows no progress line on a terminal"; fails=$((fails + 1)); fi
fi
if grep -q " runs/s, " "$dir/out"; then echo "check-cli: wise sweep shows a progress line in a pipe"; fails=$((fails + 1)); fi
if [ "$sweep_rc" -ne 130 ] || [ "$rows_kept" -lt 1 ] || [ "$rows_kept" -ge 300 ] || ! cmp -s "$dir/s1.csv" "$dir/s3.csv"; then
    echo "check-cli: Ctrl-C (exit $sweep_rc, $rows_kept rows kept) and --resume did not give the whole study's rows"; fails=$((fails + 1)); fi
# A sweep whose run 0 cannot be built keeps every figure's column, names its failed runs, exits 1.
printf '[study]\nscenario = cruise\nsampling = grid\n[set]\nrun.end = 2\ninitial.speed = ${v}\n[parameters]\nv = list 5 40 41\n' > "$dir/r0.study"
expect 1 "run 0: its scenario could not be built: no physical solution" "$wise" sweep "$dir/r0.study" --out "$dir/r0.csv"
ran=$((ran + 1))
if ! head -1 "$dir/r0.csv" | grep -q ",end V \[m/s\]," || ! grep -q "^0,5,WISE_E_NOSOLUTION," "$dir/r0.csv" || ! grep -q "^2,41,WISE_OK,2," "$dir/r0.csv"; then
    echo "check-cli: a sweep whose run 0 failed lost its figures or its failure"; cat "$dir/r0.csv"; fails=$((fails + 1)); fi
# Headings near north: a circular mean and spread (plain numbers gave a mean of 180 and sd 180).
printf '[study]\nscenario = cruise\nsampling = lhs\nruns = 40\nseed = 3\n[set]\nrun.end = 0.5\ninitial.kind = explicit\ninitial.speed = 40\ninitial.height = 1.7\ninitial.psi = ${psi}\n[parameters]\npsi = uniform -5 5\n' > "$dir/h.study"
expect 0 "failed runs: 0" "$wise" sweep "$dir/h.study" --out "$dir/h.csv"
ran=$((ran + 1))
if ! awk '/^end heading/ { m = $4; sd = $5; p5 = $6; p95 = $8; ok = (m > 355 || m < 5) && sd > 2 && sd < 4 && p5 > 350 && p95 < 10 } END { exit !ok }' "$dir/out"; then
    echo "check-cli: headings near north are not summarised on the circle:"; grep "^end heading" "$dir/out"; fails=$((fails + 1)); fi
# --resume takes only this study's rows, and leaves any other file as it was.
printf '[study]\nscenario = cruise\nsampling = random\nruns = 20\nseed = 5\n[set]\nrun.end = 1\ninitial.speed = ${v}\n[parameters]\nv = uniform 38 42\n' > "$dir/a.study"
sed 's/seed = 5/seed = 6/' "$dir/a.study" > "$dir/b.study"
sed 's/runs = 20/runs = 60/' "$dir/a.study" > "$dir/big.study"
"$wise" sweep "$dir/a.study" --out "$dir/a.csv" > /dev/null 2>&1
"$wise" sweep "$dir/b.study" --out "$dir/b.csv" > /dev/null 2>&1
"$wise" sweep "$dir/big.study" --out "$dir/big.csv" > /dev/null 2>&1
head -5 "$dir/b.csv" > "$dir/seed.csv"; cp "$dir/seed.csv" "$dir/seed.keep"
expect 2 "seed.csv, line 2: its v is" "$wise" sweep "$dir/a.study" --out "$dir/seed.csv" --resume
head -5 "$dir/a.csv" | sed '3s/^1,[^,]*,/1,garbage,/' > "$dir/garbage.csv"; cp "$dir/garbage.csv" "$dir/garbage.keep"
expect 2 "garbage.csv, line 3: its v is not a number" "$wise" sweep "$dir/a.study" --out "$dir/garbage.csv" --resume
cp "$dir/big.csv" "$dir/long.csv"
expect 2 "long.csv has more rows than this study's 20 runs" "$wise" sweep "$dir/a.study" --out "$dir/long.csv" --resume
head -5 "$dir/a.csv" | sed '4s/,WISE_OK,/,WISE_NOT_A_STATUS,/' > "$dir/status.csv"
expect 2 "status.csv, line 4: its status is not one the library names" "$wise" sweep "$dir/a.study" --out "$dir/status.csv" --resume
ran=$((ran + 1))
if ! cmp -s "$dir/seed.csv" "$dir/seed.keep" || ! cmp -s "$dir/garbage.csv" "$dir/garbage.keep" || ! cmp -s "$dir/long.csv" "$dir/big.csv"; then
    echo "check-cli: --resume changed a file that is not the study's"; fails=$((fails + 1)); fi
: > "$dir/empty.csv"
expect 0 "runs: 20" "$wise" sweep "$dir/a.study" --out "$dir/empty.csv" --resume
head -c 900 "$dir/a.csv" > "$dir/cut.csv"
expect 0 "after the rows already there" "$wise" sweep "$dir/a.study" --out "$dir/cut.csv" --resume
ran=$((ran + 1))
if ! cmp -s "$dir/empty.csv" "$dir/a.csv" || ! cmp -s "$dir/cut.csv" "$dir/a.csv"; then
    echo "check-cli: --resume of an empty file or of a row cut short did not give the study's rows"; fails=$((fails + 1)); fi
# A write failure (a file size limit of 2 KiB, its signal ignored) stops the sweep and says so.
expect 1 "lim.csv: the rows could not be written after" sh -c "trap '' XFSZ; ulimit -f 4; exec '$wise' sweep '$dir/big.study' --out '$dir/lim.csv' --jobs 2"
if grep -q "^rows: " "$dir/out"; then echo "check-cli: a sweep whose rows could not be written claims them"; fails=$((fails + 1)); fi
# the progress line: on a terminal (script(1) gives one) for a run of more than 2 s, never in a pipe
if command -v script >/dev/null 2>&1; then
    script -qc "'$wise' run takeoff --set run.dt=0.00003" /dev/null > "$dir/tty" 2>&1
    if ! grep -q "takeoff: t = .* of 35.0 s" "$dir/tty"; then echo "check-cli: no progress line on a terminal"; fails=$((fails + 1)); fi
    ran=$((ran + 1))
fi
"$wise" run takeoff --set run.dt=0.0001 > "$dir/pipe" 2>&1
if grep -q " of 35.0 s" "$dir/pipe"; then echo "check-cli: a progress line in a pipe"; fails=$((fails + 1)); fi
expect 2 "run.end is set twice" "$wise" run cruise --set run.end=2 --set run.end=3
expect 2 "neither a shipped case" "$wise" run hovercraft
expect 2 "cannot open the file" "$wise" run "$dir/missing.scn"
printf '[run]\nend = 10\n[schedule]\nelevator = step 0:0 5:1 3:2\n' > "$dir/bad.scn"
expect 2 "bad.scn:4: the times of 'elevator' must increase" "$wise" run "$dir/bad.scn"
printf '[run]\nend = 5\n[schedule]\naileron = step 0:0 2:25\n' > "$dir/limit.scn"
expect 2 "limit.scn:4: 'aileron' = 25 deg at 2 s is beyond the craft's aileron limits (-20 to 20 deg)" "$wise" run "$dir/limit.scn"
printf '[craft]\nthrust = vp\nthrust = esdu\n' > "$dir/dup.scn"
expect 2 "dup.scn:3: 'thrust' in [craft] is already given on line 2" "$wise" run "$dir/dup.scn"
printf '[run]\nname = mine\nend = 1\n[initial]\nkind = trim\nspeed = 40\nheight = 1.7\n' > "$dir/mine.scn"
expect 0 "end time: 1.00 s" "$wise" run "$dir/mine.scn"
expect 0 '"run_status": "WISE_OK"' "$wise" run "$dir/mine.scn" --json
expect 0 "end time: 0.5 s" "$wise" run "$dir/mine.scn" --set run.end=0.5 --set initial.speed=35
expect 2 "--set initial.speed=300: 'speed' = 300 is outside 0 to 150" "$wise" run "$dir/mine.scn" --set initial.height=2 --set initial.speed=300
if command -v python3 >/dev/null 2>&1 && ! "$wise" run "$dir/mine.scn" --json | python3 -c 'import json, sys; d = json.load(sys.stdin); f = {x["key"]: x for x in d["summary"]}; assert d["summary"][0]["label"] == "end time" and f["end_time"]["value"] == 1 and f["end_speed"]["unit"] == "m/s"'; then
    echo "check-cli: --json is not the summary as JSON, each figure with its key"; fails=$((fails + 1)); fi
echo "keep me" > "$dir/out.csv"
expect 2 "exists; not replacing it" "$wise" run "$dir/mine.scn" --out "$dir/out.csv"
if [ "$(cat "$dir/out.csv")" != "keep me" ]; then echo "check-cli: an existing output file was changed"; fails=$((fails + 1)); fi
expect 0 "time history: $dir/out.csv" "$wise" run "$dir/mine.scn" --out "$dir/out.csv" --force
if ! head -1 "$dir/out.csv" | grep -q "time \[s\]"; then echo "check-cli: --force did not write the history"; fails=$((fails + 1)); fi
echo "keep me too" > "$dir/out.x3d"
expect 2 "out.x3d exists; not replacing it (add --force to replace it)" "$wise" run "$dir/mine.scn" --x3d "$dir/out.x3d"
if [ "$(cat "$dir/out.x3d")" != "keep me too" ]; then echo "check-cli: an existing replay file was changed"; fails=$((fails + 1)); fi
cp "$dir/mine.scn" "$dir/keep.scn"
expect 2 "is the scenario file itself" "$wise" run "$dir/keep.scn" --out "$dir/./keep.scn" --force
if ! cmp -s "$dir/mine.scn" "$dir/keep.scn"; then echo "check-cli: the scenario file was written over"; fails=$((fails + 1)); fi
# Output that cannot be completed is an error, and nothing claims it was written.
mkdir "$dir/adir"
expect 2 "adir: the time history could not be written" "$wise" run "$dir/mine.scn" --out "$dir/adir" --force
if grep -q "time history:" "$dir/out" || [ ! -d "$dir/adir" ]; then echo "check-cli: a folder given as --out was claimed written or lost"; fails=$((fails + 1)); fi
expect 2 "adir: cannot be written (does its folder exist? is it a folder?)" "$wise" run "$dir/mine.scn" --x3d "$dir/adir" --force
if grep -q "3-D replay:" "$dir/out" || grep -q "end time" "$dir/out" || [ ! -d "$dir/adir" ]; then
    echo "check-cli: a folder given as --x3d was flown into, claimed written or lost"; fails=$((fails + 1)); fi
expect 2 "adir: cannot be written (does its folder exist? is it a folder?)" "$wise" fly "$dir/mine.scn" --out "$dir/adir" --force
expect 2 "--out needs a file name" "$wise" run "$dir/mine.scn" --out ""
# A FILE.part that a killed run left: named, kept, and replaced with --force.
echo "half" > "$dir/killed.csv.part"
expect 2 "killed.csv.part exists, left by a run that was stopped" "$wise" run "$dir/mine.scn" --out "$dir/killed.csv"
if [ "$(cat "$dir/killed.csv.part")" != "half" ]; then echo "check-cli: a .part file was touched without --force"; fails=$((fails + 1)); fi
expect 0 "time history: $dir/killed.csv" "$wise" run "$dir/mine.scn" --out "$dir/killed.csv" --force
if [ -e "$dir/killed.csv.part" ] || ! head -1 "$dir/killed.csv" | grep -q "time \[s\]"; then echo "check-cli: --force did not replace the .part"; fails=$((fails + 1)); fi
expect 2 "name the same file" "$wise" run "$dir/mine.scn" --out "$dir/same" --x3d "$dir/same"
expect 0 "3-D replay: $dir/out.x3d" "$wise" run "$dir/mine.scn" --x3d "$dir/out.x3d" --force
if ! grep -q "<OrientationInterpolator DEF='attitude'" "$dir/out.x3d"; then echo "check-cli: --x3d did not write the scene"; fails=$((fails + 1)); fi
# A real X3D browser reads the scene without a warning (Debian's view3dscene ships tovrmlx3d).
if command -v tovrmlx3d >/dev/null 2>&1; then
    if ! tovrmlx3d "$dir/out.x3d" > /dev/null 2> "$dir/x3d.err" || [ -s "$dir/x3d.err" ]; then
        echo "check-cli: tovrmlx3d does not read the scene cleanly:"; cat "$dir/x3d.err"; fails=$((fails + 1))
    else x3d_note="; tovrmlx3d reads the 3-D replay without a warning"; fi
else sh "$(dirname "$0")/skip.sh" "${BUILD:-build}" x3d-browser "tovrmlx3d (Debian: view3dscene) not installed: the 3-D replay is not read by an X3D browser"; fi
expect 2 "$dir/no/such.csv: the time history could not be written" "$wise" run "$dir/mine.scn" --out "$dir/no/such.csv"
expect 2 "$dir/no/such.x3d: cannot be written" "$wise" run "$dir/mine.scn" --x3d "$dir/no/such.x3d"
# Aerodynamics from geometry and height stability: a craft folder's tables from its surfaces,
# accepted by the craft check and flown; a lattice file; bad input named.
expect 0 "wrote: $dir/aero/aero_cl.csv" sh -c "mkdir -p '$dir/aero' && '$wise' aero wise8 --out '$dir/aero'"
expect 1 "aero_cl.csv exists: not replaced (--force replaces it)" "$wise" aero wise8 --out "$dir/aero"
expect 2 "'wise8' is a shipped craft, compiled in: say where the tables go with --out DIR" "$wise" aero wise8
expect 0 "alpha: " "$wise" trim --aero "$dir/aero"
expect 0 "verdict: " "$wise" stability --aero "$dir/aero"
expect 0 "wrote:" "$wise" aero wise8 --out "$dir/aero" --force --alpha 0:4:2 --heights 0.5,1
expect 2 "cannot use the tables in $dir/none" "$wise" trim --aero "$dir/none"
expect 0 "a copy of the wise8" "$wise" craft new "$dir/w8" --from wise8
expect 1 "w8/aero_cl.csv exists: not replaced" "$wise" aero "$dir/w8"
expect 0 "[derivatives]" "$wise" aero "$dir/w8" --force
expect 0 "ok" "$wise" craft check "$dir/w8"
expect 0 "alpha: " "$wise" trim --craft "$dir/w8"
expect 0 "end time: 40.00 s" "$wise" run cruise --craft "$dir/w8" --out "$dir/w8.csv"
expect 0 "verdict: " "$wise" stability --craft "$dir/w8"
printf '[reference]\narea = 2 m^2\n[surface w]\nmirror = yes\nsection1 = 0 m, 0 m, 0 m, 1 m, 0 deg\nsection2 = 0 m, 1 m, 0 m, 1 m, 0\n' > "$dir/bad.ini"
expect 1 "bad.ini:6: surface 'w', key 'section2': twist: '0' needs its unit" "$wise" aero "$dir/bad.ini" --out "$dir"
printf '[surface w]\nsection1 = 0 m, 0 m, 0 m, 1 m, 0 deg\nsection2 = 0 m, 1 m, 0 m, 0 m, 0 deg\nsection3 = 0 m, 0.5 m, 0 m, 1 m, 0 deg\n' > "$dir/order.ini"
expect 1 "surface 'w', section 3: out of order" "$wise" aero "$dir/order.ini" --out "$dir"
sed 's/^section2 = -7.3 m, 0 m, -3.5 m/section2 = -7.3 m, 0 m, 3.5 m/' "$dir/w8/craft.ini" > "$dir/w8/craft.tmp" && mv "$dir/w8/craft.tmp" "$dir/w8/craft.ini"
expect 1 "surface 'fin' lies" "$wise" craft check "$dir/w8"
expect 2 "--heights wants increasing heights" "$wise" aero wise8 --heights 1,0.5
expect 2 "which craft or surfaces file?" "$wise" aero
expect 0 "verdict: NOT stable in height at 7 of 72 points: alpha 10 to 14 deg" "$wise" stability
expect 0 "x_alpha 0.1286 c  x_h 0.0544 c  margin 0.0742 c: stable" "$wise" stability
expect 0 "Irodov" "$wise" stability --help
[ "$fails" -eq 0 ] || exit 1
echo "check-cli: $ran command lines behave as documented${x3d_note}"
