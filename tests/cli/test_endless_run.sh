#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# A run whose initial stable step would need more than 10^9 steps to reach its end time (here a
# Mie-Grueneisen sound speed of 5.33e42 m/s: a step of 1e-48 s) is refused at set-up with exit 2
# and a message naming the step, and leaves no output; before, it stepped for ever.
set -u
shatter=$1
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
sed -e 's/c0: 5330 m\/s/c0: 5.33e42 m\/s/' "$root/examples/piston-elastic-plastic-1d.yaml" > "$tmp/deck.yaml"
grep -q "5.33e42" "$tmp/deck.yaml" || fail "the piston example no longer has the sound speed this test edits"
timeout 60 "$shatter" run "$tmp/deck.yaml" --out "$tmp/out" --no-plots 2> "$tmp/log"
code=$?
[ $code -eq 2 ] || { cat "$tmp/log"; fail "exit $code, not 2"; }
grep -q "steps to reach .* more than 10^9" "$tmp/log" || { cat "$tmp/log"; fail "the refusal does not say why"; }
[ ! -e "$tmp/out" ] || fail "a refused run left an output folder"
echo "ok: $(cat "$tmp/log")"
