// SPDX-License-Identifier: Apache-2.0
// A whole run: build the bodies, step to the end time, sample gauges, write frames,
// checkpoints, gauge CSVs, the energy history, plots and summary.json.
#pragma once
#include <string>

#include "io/config.hpp"

namespace shatter {

struct RunOptions {
  std::string outDir;
  int threads = 0;            // 0: OpenMP default
  bool force = false;         // replace an existing output folder
  bool resume = false;        // continue from outDir/checkpoint/state.h5
  bool endTimeGiven = false;  // the end time is --end-time's, not the deck's
  bool plots = true;
};

// Runs the deck; returns the process exit code (0 done, 3 unstable, 4 an output file could not
// be written, 130 interrupted).
// Throws InputError for problems the user must fix (exit code 2).
int runDeck(const Config& cfg, const RunOptions& options);

}  // namespace shatter
