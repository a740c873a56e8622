#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Output folders: --force replaces only the folder of a previous run, and only once the new run
# has passed set-up; never the current folder, a folder above it or a file; the problem name
# cannot leave runs/; a lock keeps two runs out of one folder and a killed run's lock is taken
# over; material-test --out DIR/ writes DIR and leaves a sibling DIR.tmp alone.
set -u
shatter=$1
tmp=$(mktemp -d)
holder=
cleanup() {
  [ -n "$holder" ] && kill -KILL "$holder" 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir "$tmp/work"
cd "$tmp/work" || exit 1

deck() {  # deck NAME END_TIME [EXTRA LINES]: a 10-particle copper bar
  printf 'problem: %s\ndimension: 1\nend_time: %s\nbodies:\n' "$1" "$2"
  printf '  bar: {material: copper-mie-gruneisen, resolution: 1 mm, box: {min: [0], max: [10 mm]}}\n'
  [ $# -gt 2 ] && printf '%s\n' "$3"
}
deck tiny "0.2 us" > tiny.yaml

"$shatter" run tiny.yaml --no-plots 2> log || { cat log; fail "the first run failed"; }
[ -f runs/tiny/summary.json ] || fail "no runs/tiny/summary.json"
[ ! -e runs/tiny/shatter.lock ] || fail "the lock file outlived its run"

# --force replaces a previous run, emptying it.
touch runs/tiny/stale-result.txt
"$shatter" run tiny.yaml --force --no-plots 2> log || { cat log; fail "--force on a previous run failed"; }
[ ! -e runs/tiny/stale-result.txt ] || fail "--force kept a file of the previous run"
[ -f runs/tiny/summary.json ] || fail "--force left no summary.json"

# A deck refused at set-up (a body clipped away by a boundary) leaves the previous run alone.
deck tiny "0.2 us" "  chip: {material: copper-mie-gruneisen, resolution: 1 mm, box: {min: [20 mm], max: [21 mm]}}
boundaries: [{type: roller, plane: x = 15 mm}]" > setup-fails.yaml
"$shatter" run setup-fails.yaml --force --no-plots 2> log
[ $? -eq 2 ] || fail "a deck refused at set-up did not exit with 2"
[ -f runs/tiny/summary.json ] || fail "a deck refused at set-up deleted the previous run"

# The current folder, a folder above it, a file and a folder that is no run are never replaced.
for out in . .. "$tmp" ./; do
  "$shatter" run tiny.yaml --out "$out" --force --no-plots 2> log
  [ $? -eq 2 ] || fail "--out '$out' --force was not refused"
  grep -q "current folder" log || { cat log; fail "--out '$out': the refusal does not say why"; }
done
[ -f tiny.yaml ] || fail "the current folder was emptied"
echo results > afile
"$shatter" run tiny.yaml --out afile --force --no-plots 2> log
[ $? -eq 2 ] || fail "--out FILE --force was not refused"
[ -f afile ] && [ "$(cat afile)" = results ] || fail "--out FILE --force replaced the file"
mkdir notes && echo keep > notes/keep.txt
"$shatter" run tiny.yaml --out notes --force --no-plots 2> log
[ $? -eq 2 ] || fail "--force on a folder that holds no run was not refused"
grep -q "summary.json" log || { cat log; fail "the refusal does not name the marker files"; }
[ -f notes/keep.txt ] || fail "--force emptied a folder that holds no run"

# The problem name is one folder name inside runs/.
for name in '".."' '"../../x"' '"/tmp/x"' '"."'; do
  deck "$name" "0.2 us" > named.yaml
  "$shatter" run named.yaml --force --no-plots 2> log
  [ $? -eq 2 ] || fail "problem: $name was not refused"
  grep -q "named.yaml:1:10: problem names the output folder" log || { cat log; fail "problem: $name: no file:line:col"; }
done
[ -f tiny.yaml ] && [ ! -e ../x ] || fail "a problem name reached outside runs/"

# A lock held by a live process keeps a second run out and its folder intact.
echo $$ > runs/tiny/shatter.lock
(exec 9>> runs/tiny/shatter.lock && flock -n 9 && exec sleep 60) &
holder=$!  # sleep itself holds the lock
sleep 0.5
"$shatter" run tiny.yaml --force --no-plots 2> log
[ $? -eq 2 ] || fail "a locked folder was not refused"
grep -q "in use by another shatter run (pid $$)" log || { cat log; fail "the refusal does not name the lock's pid"; }
[ -f runs/tiny/summary.json ] || fail "a refused run deleted the locked folder's results"
kill -KILL "$holder"
wait "$holder" 2>/dev/null
holder=

# The lock of a killed run (its pid in an unlocked file) is stale and taken over.
"$shatter" run tiny.yaml --force --no-plots 2> log || { cat log; fail "a stale lock was not taken over"; }
grep -q "stale" log || { cat log; fail "taking over a stale lock is not reported"; }
[ ! -e runs/tiny/shatter.lock ] || fail "the lock file outlived its run"

# Two real runs on one folder: the second is refused while the first runs; killed, the first
# one's lock is taken over.
deck long "1 s" > long.yaml
"$shatter" run long.yaml --out busy --no-plots 2> first.log &
first=$!
for _ in $(seq 1 200); do
  [ -f busy/shatter.lock ] && break
  sleep 0.05
done
[ -f busy/shatter.lock ] || { kill -KILL $first; fail "the first run made no lock file"; }
"$shatter" run long.yaml --out busy --force --no-plots 2> log
code=$?
kill -0 $first 2>/dev/null || fail "the first run ended before the second started; lengthen it"
[ $code -eq 2 ] || { kill -KILL $first; fail "a second run on a busy folder exited with $code"; }
grep -q "in use by another shatter run (pid $first)" log || { cat log; kill -KILL $first; fail "no 'in use' message"; }
kill -KILL $first
wait $first 2>/dev/null
"$shatter" run tiny.yaml --out busy --force --no-plots 2> log || { cat log; fail "the killed run's lock was not taken over"; }
grep -q "stale" log || fail "the killed run's stale lock is not reported"

# material-test --out DIR/: the results land in DIR; a sibling DIR.tmp is not touched.
mkdir mt.tmp && echo mine > mt.tmp/keep.txt
"$shatter" material-test copper-mie-gruneisen --path hydrostatic --to 0.01 --out mt/ --no-plots \
  2> log || { cat log; fail "material-test --out DIR/ failed"; }
[ -s mt/summary.json ] && [ -s mt/material_test.csv ] || fail "material-test --out DIR/ wrote no results in DIR"
[ -f mt.tmp/keep.txt ] || fail "material-test deleted the sibling DIR.tmp"
"$shatter" material-test copper-mie-gruneisen --path hydrostatic --to 0.02 --out mt/ --force \
  --no-plots 2> log || { cat log; fail "material-test --out DIR/ --force failed"; }
grep -q '"targets": \[' mt/summary.json && grep -q '0.02' mt/summary.json || fail "--force did not replace the results"
[ -f mt.tmp/keep.txt ] || fail "material-test --force deleted the sibling DIR.tmp"
ls -a | grep -q '\.tmp-' && fail "material-test left its temporary folder"
"$shatter" material-test copper-mie-gruneisen --path hydrostatic --to 0.01 --out notes --force \
  --no-plots 2> log
[ $? -eq 2 ] || fail "material-test --force on a folder that holds no results was not refused"
[ -f notes/keep.txt ] || fail "material-test --force emptied a folder that holds no results"
"$shatter" material-test copper-mie-gruneisen --path hydrostatic --to 0.01 --out . --force \
  --no-plots 2> log
[ $? -eq 2 ] || fail "material-test --out . was not refused"
[ -f tiny.yaml ] || fail "material-test --out . emptied the current folder"
echo "ok: output folders"
