#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Bodies whose shapes overlap are run, with a warning naming both and the place: printed by
# `check` and `run`, and listed in summary.json. Bodies that only touch give no warning.
set -u
shatter=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/deck.yaml" <<'DECK'
problem: overlap
dimension: 2
end_time: 0.1 us
bodies:
  plate: {material: westerly-granite, resolution: 1 mm, box: {min: [0, 0], max: [10 mm, 10 mm]}}
  window: {material: pmma, resolution: 1 mm, box: {min: [0, -10 mm], max: [10 mm, 0]}}
  ball: {material: pmma, resolution: 1 mm, sphere: {center: [10 mm, 10 mm], radius: 3 mm}}
bonded: [[plate, window]]
DECK
"$shatter" check "$tmp/deck.yaml" > "$tmp/out" 2> "$tmp/err" || { cat "$tmp/err"; exit 1; }
grep -q "warning: $tmp/deck.yaml:7:3: bodies 'plate' and 'ball' overlap" "$tmp/err" || { echo "FAIL: check gives no overlap warning"; cat "$tmp/err"; exit 1; }
[ "$(grep -c warning "$tmp/err")" -eq 1 ] || { echo "FAIL: bodies that touch were warned about"; cat "$tmp/err"; exit 1; }
"$shatter" run "$tmp/deck.yaml" --out "$tmp/run" --no-plots 2> "$tmp/err" || { cat "$tmp/err"; exit 1; }
grep -q "warning: .*bodies 'plate' and 'ball' overlap" "$tmp/err" || { echo "FAIL: run gives no overlap warning"; exit 1; }
python3 - "$tmp/run/summary.json" <<'PY' || exit 1
import json, sys
w = json.load(open(sys.argv[1])).get("warnings", [])
if len(w) != 1 or "bodies 'plate' and 'ball' overlap" not in w[0]:
    sys.exit(f"FAIL: summary.json warnings: {w}")
PY
sed -i '/^  ball:/d' "$tmp/deck.yaml"
"$shatter" check "$tmp/deck.yaml" > /dev/null 2> "$tmp/err" || { cat "$tmp/err"; exit 1; }
! grep -q warning "$tmp/err" || { echo "FAIL: a warning without overlap"; cat "$tmp/err"; exit 1; }
echo "ok: overlapping bodies are warned about in check, run and summary.json"
