#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Output paths and problem names reach the plot step as arguments, never through a shell: an
# --out folder, or a deck's problem name (without --out), holding quotes, ';', '$( )' and
# backticks runs no command, the run writes exactly the folder it was given, and its plots are
# drawn there.
set -u
shatter=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir "$tmp/work"
cd "$tmp/work" || exit 1
plots=0
if command -v python3 > /dev/null && python3 -c 'import matplotlib' 2> /dev/null; then plots=1; fi

deck() {  # deck PROBLEM: a 10-particle copper bar, 0.2 us
  printf 'problem: "%s"\ndimension: 1\nend_time: 0.2 us\nbodies:\n' "$1"
  printf '  bar: {material: copper-mie-gruneisen, resolution: 1 mm, box: {min: [0], max: [10 mm]}}\n'
}
deck tiny > tiny.yaml

hostile="a'b; touch PWNED1; '\$(touch PWNED2)\`touch PWNED3\`\"c"
"$shatter" run tiny.yaml --out "$tmp/work/$hostile" 2> log || { cat log; fail "a run with a hostile --out failed"; }
[ -f "$tmp/work/$hostile/summary.json" ] || { ls -la; fail "the run did not write the folder it was given"; }
if [ "$plots" = 1 ]; then
  ls "$tmp/work/$hostile/plots/"*.png > /dev/null 2>&1 || { ls -la "$tmp/work/$hostile"; fail "no plots in the hostile folder"; }
fi
found=$(find "$tmp" / -maxdepth 1 -name 'PWNED*' 2> /dev/null; find "$tmp" -name 'PWNED*' 2> /dev/null)
[ -z "$found" ] || fail "a command in --out ran: $found"
echo "ok: a hostile --out is written as named and runs nothing (plots: $plots)"

# Without --out the problem name makes one folder under runs/, and runs nothing either.
deck "x'; touch PWNED4; echo '" > named.yaml
"$shatter" run named.yaml 2> log || { cat log; fail "a run with a hostile problem name failed"; }
n=$(find runs -mindepth 1 -maxdepth 1 | wc -l)
[ "$n" = 1 ] || { ls -la runs; fail "the problem name made $n entries under runs/"; }
[ -f "$(find runs -mindepth 1 -maxdepth 1)/summary.json" ] || fail "no summary under runs/"
found=$(find "$tmp" -name 'PWNED*' 2> /dev/null)
[ -z "$found" ] || fail "a command in the problem name ran: $found"
echo "ok: a hostile problem name stays one folder under runs/ and runs nothing"
