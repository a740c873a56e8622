// SPDX-License-Identifier: Apache-2.0
// What a deck may ask for but rarely means, reported as warnings (printed, and listed in
// summary.json) instead of refusals: bodies whose shapes overlap, so that their particles start
// inside one another.
#pragma once
#include <string>
#include <vector>

#include "io/config.hpp"

namespace shatter {

// One "file:line:col: what" line per warning, in the order of the deck's bodies.
std::vector<std::string> deckWarnings(const Config& cfg);

}  // namespace shatter
