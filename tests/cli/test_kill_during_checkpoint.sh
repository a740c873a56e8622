#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# SIGKILL while a checkpoint is being written: a checkpoint is written to state.h5.tmp and renamed
# over state.h5 only when complete, so a kill that lands mid-write leaves the previous checkpoint
# whole. The run (40 000 particles, a 13 MB checkpoint every 4 steps) is killed the moment the
# partial file appears; the resume ignores it, starts from the last complete checkpoint and ends
# bitwise equal to the uninterrupted run.
set -u
shatter=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cat > "$tmp/deck.yaml" <<'DECK'
problem: kill-during-checkpoint
dimension: 2
end_time: 0.8 us
bodies:
  plate:
    material: copper-mie-gruneisen
    resolution: 0.2 mm
    box: {min: [0, 0], max: [40 mm, 40 mm]}
    velocity: [0, -100 m/s]
boundaries:
  - {type: stonewall, plane: y = 0}
output: {every: 0.4 us}
checkpoint: {every_steps: 4}
DECK
"$shatter" run "$tmp/deck.yaml" --out "$tmp/whole" --threads 2 --no-plots 2> "$tmp/whole.log" || { cat "$tmp/whole.log"; fail "the uninterrupted run failed"; }

landed=0
for attempt in 1 2 3 4 5; do
  dir="$tmp/killed$attempt"
  "$shatter" run "$tmp/deck.yaml" --out "$dir" --threads 2 --no-plots 2> "$dir.log" &
  pid=$!
  # Wait for the second checkpoint's partial file (the first complete one is then in place).
  seen=0
  while kill -0 $pid 2> /dev/null; do
    if [ -f "$dir/checkpoint/state.h5.tmp" ]; then
      seen=$((seen + 1))
      if [ $seen -ge 2 ] && [ -f "$dir/checkpoint/state.h5" ]; then kill -KILL $pid; break; fi
      while [ -f "$dir/checkpoint/state.h5.tmp" ]; do :; done
    fi
  done
  wait $pid 2> /dev/null
  if [ -f "$dir/checkpoint/state.h5.tmp" ] && [ ! -f "$dir/final_state.h5" ]; then landed=1; break; fi
done
[ $landed = 1 ] || fail "in 5 attempts no kill landed while a checkpoint was being written"
echo "ok: killed mid-write on attempt $attempt ($(stat -c %s "$dir/checkpoint/state.h5.tmp") of $(stat -c %s "$dir/checkpoint/state.h5") bytes written)"

"$shatter" run "$tmp/deck.yaml" --resume "$dir" --threads 2 --no-plots 2> "$dir.resume.log" || { cat "$dir.resume.log"; fail "the resume after a kill mid-write failed"; }
grep "resumed at" "$dir.resume.log"
for f in final_state.h5 energy.csv; do
  cmp "$tmp/whole/$f" "$dir/$f" || fail "$f of the resumed run differs from the uninterrupted one"
done
echo "ok: the resume from the last complete checkpoint is bitwise equal to the uninterrupted run"
