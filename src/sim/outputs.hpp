// SPDX-License-Identifier: Apache-2.0
// The files a run writes as it goes: field frames (VTU + PVD), the energy history and the gauge
// histories (CSV). Every write is checked (OutputError names the file) and atomic.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "sim/run_state.hpp"
#include "sim/simulation.hpp"

namespace shatter {

// Writes the next frame of every solver's published fields and the .pvd that lists them all.
template <int Dim>
void writeFrame(const std::filesystem::path& out, const Simulation<Dim>& sim,
                const std::vector<std::string>& fields, RunState<Dim>& rs);

// energy.csv and gauges/NAME.csv. Energies are per metre in plane strain (per m^2 in 1D); an
// axisymmetric run's are full-body values (the solvers multiply their per-radian sums by 2 pi).
template <int Dim>
void writeHistories(const std::filesystem::path& out, const RunState<Dim>& rs, bool axisymmetric);

// Appends (time, kinetic, internal, total) to the energy history.
template <int Dim>
void recordEnergy(const Simulation<Dim>& sim, RunState<Dim>& rs);

// A CSV of `columns` columns from rows stored one after the other.
void writeCsv(const std::string& path, const std::string& header, const std::vector<double>& rows,
              int columns);

}  // namespace shatter
