// ParaView-readable particle output: one VTK XML unstructured grid (.vtu, raw appended binary)
// per frame and a .pvd collection that lists the frames with their times.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "sph/particles.hpp"

namespace shatter {

template <int Dim>
void writeVtu(const std::string& path, const sph::Particles<Dim>& p,
              const std::vector<std::string>& fields);

void writePvd(const std::string& path, const std::vector<std::pair<double, std::string>>& frames);

}  // namespace shatter
