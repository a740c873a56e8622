#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# A long run is never silent: on a stderr that is not a terminal it prints a progress line
# (simulated time, step, steps/s, ETA) at least every 10 s of wall time. And --end-time obeys the
# deck's frame limit: an end time that, with the deck's output interval, asks for more than
# 10^5 frames is refused (exit 2, no output folder; on resume the run is left as it was),
# naming the longest end time allowed.
set -u
shatter=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $1"; exit 1; }
cat > "$tmp/deck.yaml" <<'DECK'
problem: long-run
dimension: 3
end_time: 1 s
bodies:
  block: {material: copper-mie-gruneisen, resolution: 1 mm, velocity: [100 m/s, 0, 0],
          box: {min: [0, 0, 0], max: [30 mm, 30 mm, 30 mm]}}
output: {every: 0.1 s}
DECK
"$shatter" run "$tmp/deck.yaml" --out "$tmp/run" --no-plots --threads 1 2> "$tmp/err" &
pid=$!
for _ in $(seq 1 150); do
  grep -q "step [0-9]*  .* steps/s  ETA" "$tmp/err" && break
  sleep 0.1
done
kill -KILL $pid 2> /dev/null
wait $pid 2> /dev/null
grep -q "^t = .* s / 1 s  step [0-9]*  .* steps/s  ETA" "$tmp/err" || { cat "$tmp/err"; fail "no progress line within 15 s"; }
echo "ok: a long run reports its progress: $(grep -m1 "steps/s" "$tmp/err")"

"$shatter" run "$tmp/deck.yaml" --out "$tmp/frames" --no-plots --end-time 1e6s 2> "$tmp/err"
code=$?
[ $code -eq 2 ] || { cat "$tmp/err"; fail "--end-time asking for 10^7 frames: exit $code, not 2"; }
grep -q "error: --end-time 1e6s: with output every 0.1 s the run writes more than 100000 frames; choose --end-time <= 10000 s" "$tmp/err" \
  || { cat "$tmp/err"; fail "the message does not name the frame limit"; }
[ ! -e "$tmp/frames" ] || fail "a refused --end-time left an output folder"
# The same on resume: the finished run is left as it was.
"$shatter" run "$tmp/deck.yaml" --out "$tmp/short" --no-plots --end-time 0.2us 2> "$tmp/err" || { cat "$tmp/err"; fail "a short run"; }
cp "$tmp/short/summary.json" "$tmp/summary.before"
"$shatter" run "$tmp/deck.yaml" --resume "$tmp/short" --no-plots --end-time 1e6s 2> "$tmp/err"
code=$?
[ $code -eq 2 ] || { cat "$tmp/err"; fail "resume with --end-time asking for 10^7 frames: exit $code, not 2"; }
grep -q "more than 100000 frames" "$tmp/err" || { cat "$tmp/err"; fail "the resume's message does not name the frame limit"; }
cmp -s "$tmp/short/summary.json" "$tmp/summary.before" || fail "a refused resume changed the run"
echo "ok: --end-time is held to the frame limit, on resume too"
