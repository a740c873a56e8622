#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# An interface-velocity gauge whose two bodies never both come within a kernel support of its
# point reads one body's velocity (or 0), not an interface's: the run warns, naming the gauge,
# its place in the deck and what it read, on stderr and in summary.json. A gauge at a face the
# two bodies share gives no warning, and what a gauge reached is kept in the checkpoint for a resumed run.
set -u
shatter=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
deck() {  # $1: the window's lower edge (mm), $2: the gauge's y (mm)
  cat > "$tmp/deck.yaml" <<DECK
problem: gauge-reach
dimension: 2
end_time: 0.5 us
bodies:
  plate: {material: westerly-granite, resolution: 1 mm, velocity: [0, 100 m/s],
          box: {min: [0, -10 mm], max: [10 mm, 0]}}
  window: {material: pmma, resolution: 1 mm, box: {min: [0, $1 mm], max: [10 mm, $(($1 + 10)) mm]}}
gauges:
  visar: {type: interface-velocity, between: [plate, window], at: [5 mm, $2 mm]}
DECK
}
warnings() {  # the summary's warnings, one per line
  python3 -c 'import json,sys; [print(w) for w in json.load(open(sys.argv[1])).get("warnings", [])]' "$1"
}
run() {  # $1: the output folder
  "$shatter" run "$tmp/deck.yaml" --out "$tmp/$1" --no-plots 2> "$tmp/err" || { echo "FAIL: run"; cat "$tmp/err"; exit 1; }
}

# The window 20 mm away: the gauge at the plate's face sees the plate alone.
deck 20 0
run far
grep -q "warning: $tmp/deck.yaml:9:3: interface gauge 'visar': bodies 'plate' and 'window' never both came within a kernel support of its point, so it read the velocity of 'plate' alone" "$tmp/err" \
  || { echo "FAIL: no warning for a gauge whose window is out of reach"; cat "$tmp/err"; exit 1; }
warnings "$tmp/far/summary.json" | grep -q "interface gauge 'visar'.*'plate' alone" \
  || { echo "FAIL: summary.json lacks the gauge warning"; warnings "$tmp/far/summary.json"; exit 1; }

# The gauge 50 mm from both bodies reads 0.
deck 20 -50
run nowhere
grep -q "interface gauge 'visar'.*so it read 0 throughout" "$tmp/err" \
  || { echo "FAIL: no warning for a gauge away from both bodies"; cat "$tmp/err"; exit 1; }

# The window on the plate's face: no warning.
deck 0 0
run touching
! grep -q warning "$tmp/err" || { echo "FAIL: a warning for a gauge at a shared face"; cat "$tmp/err"; exit 1; }
[ -z "$(warnings "$tmp/touching/summary.json")" ] || { echo "FAIL: summary.json warns at a shared face"; exit 1; }

# Run to 0.2 us, then resumed to the end: the resumed run still knows what the gauge reached.
deck 20 0
"$shatter" run "$tmp/deck.yaml" --out "$tmp/split" --no-plots --end-time 0.2us 2> "$tmp/err" || { cat "$tmp/err"; exit 1; }
/usr/bin/python3 -c 'import h5py,sys; r = int(h5py.File(sys.argv[1])["gauges/visar/reached"][()]); sys.exit(0 if r == 1 else f"FAIL: the checkpoint says the gauge reached {r}, not 1 (the plate alone)")' "$tmp/split/checkpoint/state.h5" || exit 1
"$shatter" run "$tmp/deck.yaml" --resume "$tmp/split" --no-plots 2> "$tmp/err" || { echo "FAIL: resume"; cat "$tmp/err"; exit 1; }
grep -q "interface gauge 'visar'.*'plate' alone" "$tmp/err" || { echo "FAIL: the resumed run lost the gauge warning"; cat "$tmp/err"; exit 1; }
echo "ok: interface gauges out of reach of their bodies are warned about, at a shared face not"
