// SPDX-License-Identifier: Apache-2.0
// The deck's FDEM parts: the `fdem:` block of solver options, and an FDEM body's `mesh:` and
// `cracks:` blocks.
#pragma once
#include "io/config.hpp"
#include "io/yaml_reader.hpp"

namespace shatter {

void readFdemOptions(const YamlReader& r, const YAML::Node& n, fdem::Options& o);
// Reads `mesh:` and `cracks:` of body node `n` into `b`; a mesh file is resolved relative to the
// deck's folder. Refuses both blocks on a body of another solver.
void readFdemBody(const YamlReader& r, const YAML::Node& n, BodyConfig& b);

}  // namespace shatter
