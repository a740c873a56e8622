#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# --threads outside 1 .. 4 per core is refused with exit code 2 and a short message that names
# the allowed range (not a 309-digit number); a count inside it runs.
set -u
shatter=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
printf 'problem: threads\ndimension: 1\nend_time: 0.2 us\nbodies:\n  bar: {material: copper-mie-gruneisen, resolution: 1 mm, box: {min: [0], max: [10 mm]}}\n' \
  > "$tmp/deck.yaml"
cores=$(getconf _NPROCESSORS_ONLN)  # as std::thread::hardware_concurrency counts them
for n in 0 -1 $((4 * cores + 1)) 10000; do
  "$shatter" run "$tmp/deck.yaml" --out "$tmp/out" --threads "$n" --no-plots 2> "$tmp/err"
  [ $? -eq 2 ] || fail "--threads $n: exit code not 2"
  grep -q "not in range 1 to " "$tmp/err" || { cat "$tmp/err"; fail "--threads $n: no range in the message"; }
  [ "$(head -1 "$tmp/err" | wc -c)" -lt 80 ] || { cat "$tmp/err"; fail "--threads $n: the message is not short"; }
  [ ! -e "$tmp/out" ] || fail "--threads $n: output written"
done
"$shatter" run "$tmp/deck.yaml" --out "$tmp/out" --threads 1 --no-plots 2> "$tmp/err" || { cat "$tmp/err"; fail "--threads 1 did not run"; }
echo "ok: --threads range"
