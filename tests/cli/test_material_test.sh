#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# `shatter material-test`: writes CSV, summary and plots; rejects bad options with exit code 2 and
# leaves no output; never replaces a folder without --force.
set -u
shatter=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$shatter" material-test concrete-48mpa-hjc --path hydrostatic --to 0.05 --to 0.02 --rate 1/s \
  --out "$tmp/hjc" || fail "hydrostatic run exited with $?"
[ -s "$tmp/hjc/material_test.csv" ] || fail "no material_test.csv"
[ -s "$tmp/hjc/summary.json" ] || fail "no summary.json"
for p in stress_strain pressure_volume meridian damage; do
  [ -s "$tmp/hjc/plots/$p.png" ] || fail "no plots/$p.png"
done
rows=$(wc -l < "$tmp/hjc/material_test.csv")
[ "$rows" -gt 100 ] || fail "only $rows CSV rows"

"$shatter" material-test concrete-48mpa-hjc --path hydrostatic --to 0.05 --out "$tmp/hjc" \
  --no-plots 2> "$tmp/err"
[ $? -eq 2 ] || fail "an existing folder was not refused"
grep -q "force" "$tmp/err" || fail "the refusal does not mention --force"

"$shatter" material-test concrete-48mpa-hjc --path biaxial --to 0.05 --out "$tmp/bad" 2> "$tmp/err"
[ $? -eq 2 ] || fail "unknown path: exit code not 2"
grep -q "uniaxial-strain" "$tmp/err" || fail "unknown path: the known paths are not listed"
[ ! -e "$tmp/bad" ] || fail "output written for a bad path"

"$shatter" material-test concrete-48mpa-hjc --path triaxial --to 0.01 --out "$tmp/bad" 2> "$tmp/err"
[ $? -eq 2 ] || fail "triaxial without --pressure: exit code not 2"

"$shatter" material-test concrete-48mpa-hjc --path uniaxial-stress --to 0.01 --rate "5 m/s" \
  --out "$tmp/bad" 2> "$tmp/err"
[ $? -eq 2 ] || fail "a rate in m/s: exit code not 2"
grep -q "rate" "$tmp/err" || fail "wrong-unit rate: the message does not name --rate"
[ ! -e "$tmp/bad" ] || fail "output written for a bad option"
"$shatter" material-test concrete-48mpa-hjc --path hydrostatic --to 0.01 --temperature "-5 K" \
  --out "$tmp/bad" 2> "$tmp/err"
[ $? -eq 2 ] || fail "a negative absolute temperature: exit code not 2"
grep -q "temperature" "$tmp/err" || fail "negative temperature: the message does not name --temperature"
[ ! -e "$tmp/bad" ] || fail "output written for a negative temperature"
echo "ok: material-test"

# A test of 2^31 - 1 steps per leg is never silent: a progress line (step, fraction, ETA) within
# 10 s of wall time, at least, on a stderr that is not a terminal.
"$shatter" material-test copper-ofhc-johnson-cook --path uniaxial-strain --to 0.1 \
  --steps 2147483647 --out "$tmp/long" --no-plots 2> "$tmp/long.err" &
pid=$!
for _ in $(seq 1 130); do
  grep -q "material-test: step" "$tmp/long.err" && break
  sleep 0.1
done
kill -KILL $pid 2> /dev/null
wait $pid 2> /dev/null
grep -q "material-test: step [0-9]* of 2147483647 (.*%)  ETA" "$tmp/long.err" || { cat "$tmp/long.err"; fail "no progress within 13 s"; }
[ ! -e "$tmp/long" ] || fail "a killed material-test left its output folder"
echo "ok: a long material-test reports its progress: $(head -1 "$tmp/long.err")"
