// SPDX-License-Identifier: Apache-2.0
// The deck's `fem:` block of FEM solver options.
#pragma once
#include "fem/options.hpp"
#include "io/yaml_reader.hpp"

namespace shatter {

void readFemOptions(const YamlReader& r, const YAML::Node& n, fem::Options& o);

}  // namespace shatter
