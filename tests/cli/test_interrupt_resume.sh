#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# A run stopped with Ctrl-C (SIGINT) ends with exit code 130 and, resumed, writes the same outputs
# byte for byte as an uninterrupted run: every frame, fields.pvd, energy.csv, the gauge CSVs, the
# final state and summary.json apart from what depends on the session (wall times, speeds,
# memory, steps of this session). Resuming the finished run without a later --end-time, or with
# an earlier one, is refused with exit code 2.
set -u
shatter=$1
root=$2
tmp=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$tmp"' EXIT
deck="$tmp/interrupt.yaml"
sed -e 's/^end_time: 18 us/end_time: 14 us/' -e 's/resolution: 0.2 mm/resolution: 0.4 mm/' \
  -e 's/^output: {every: 1 us,/output: {every: 1.5 us,/' "$root/examples/flyer-plate-granite.yaml" > "$deck"
echo "checkpoint: {every_steps: 1000}" >> "$deck"

"$shatter" run "$deck" --out "$tmp/whole" --threads 1 --no-plots 2> "$tmp/whole.log" || { cat "$tmp/whole.log"; exit 1; }

"$shatter" run "$deck" --out "$tmp/stopped" --threads 1 --no-plots 2> "$tmp/stopped.log" &
pid=$!
# Frame 2 is written inside the step loop, where Ctrl-C is handled.
for _ in $(seq 1 1200); do
  [ -f "$tmp/stopped/fields/frame_00002.vtu" ] && break
  sleep 0.05
done
kill -INT $pid 2>/dev/null
wait $pid
code=$?
[ $code -eq 130 ] || { echo "FAIL: an interrupted run exits with $code, not 130"; cat "$tmp/stopped.log"; exit 1; }
grep -q '"status": "interrupted"' "$tmp/stopped/summary.json" || { echo "FAIL: summary does not say interrupted"; exit 1; }

"$shatter" run "$deck" --resume "$tmp/stopped" --threads 1 --no-plots 2> "$tmp/resume.log" || { cat "$tmp/resume.log"; exit 1; }
grep "resumed at" "$tmp/resume.log"

(cd "$tmp/whole" && find fields gauges -type f | sort) > "$tmp/whole.files"
(cd "$tmp/stopped" && find fields gauges -type f | sort) > "$tmp/stopped.files"
diff "$tmp/whole.files" "$tmp/stopped.files" || { echo "FAIL: the resumed run has other frames or gauges"; exit 1; }
for f in $(cat "$tmp/whole.files") fields.pvd energy.csv final_state.h5; do
  cmp "$tmp/whole/$f" "$tmp/stopped/$f" || { echo "FAIL: $f differs after Ctrl-C and resume"; exit 1; }
done
python3 - "$tmp/whole/summary.json" "$tmp/stopped/summary.json" <<'PY' || exit 1
import json, sys
session = {"wall_time_s", "throughput",
           "phase_seconds", "peak_memory_bytes", "steps_this_session"}
a, b = ({k: v for k, v in json.load(open(p)).items() if k not in session} for p in sys.argv[1:])
if a != b:
    for k in sorted(set(a) | set(b)):
        if a.get(k) != b.get(k):
            print(f"FAIL: summary.json differs in {k}: {a.get(k)} / {b.get(k)}")
    sys.exit(1)
PY
echo "ok: Ctrl-C then resume writes the uninterrupted run's outputs byte for byte"

# The finished run: resuming it needs a later --end-time.
cp -r "$tmp/whole" "$tmp/finished"
expect_refusal() {  # words, then options
  local words=$1
  shift
  "$shatter" run "$deck" --resume "$tmp/finished" --no-plots "$@" 2> "$tmp/err"
  local code=$?
  [ $code -eq 2 ] || { echo "FAIL: exit code $code for resume $*"; cat "$tmp/err"; exit 1; }
  grep -qi -- "$words" "$tmp/err" || { echo "FAIL: the refusal does not say '$words'"; cat "$tmp/err"; exit 1; }
  cmp "$tmp/whole/fields.pvd" "$tmp/finished/fields.pvd" || { echo "FAIL: a refused resume changed the run"; exit 1; }
  cmp "$tmp/whole/energy.csv" "$tmp/finished/energy.csv" || { echo "FAIL: a refused resume changed the run"; exit 1; }
}
expect_refusal "already finished"
expect_refusal "already finished" --end-time 14us
expect_refusal "before the time the run has reached" --end-time 10us
echo "ok: a finished run resumes only to a later --end-time"
