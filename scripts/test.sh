#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Quick start 2: set up, build and run every test (ctest), then the unit and verification tests
# again under AddressSanitizer + UBSan (the long validation runs and cross-checks are left to the
# Release pass).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
(cd build && ctest --output-on-failure -j 2)
if [ "${SHATTER_SKIP_SANITIZERS:-0}" != 1 ]; then
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHATTER_SANITIZE=ON \
    -DSHATTER_BUILD_BENCH=OFF > /dev/null
  cmake --build build-asan --target shatter_tests shatter
  export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1
  export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp"
  build-asan/shatter_tests --gtest_filter='-RubberRings.*:FlyerPlate.*:Fem.TaylorBar*:Fem2d.AxisymmetricTaylorBar*:Verney.*:ViscositySwitch.RodRebounds*:TotalLagrangian.AxisymmetricThinRod*:TotalLagrangian.AxisymmetricTaylorBar*'
  for deck in tests/decks/bad/*.yaml; do
    bash tests/cli/bad_deck.sh build-asan/shatter "$deck" > /dev/null
  done
  echo "sanitizer pass: ok"
fi
