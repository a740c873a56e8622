// SPDX-License-Identifier: Apache-2.0
// What evolves during a run besides the solvers' state: gauges, the energy history, the frames
// written, the output schedule and the reference values of the conservation errors. Saved in
// and restored from the checkpoint with the solvers.
#pragma once
#include <vector>

#include "sim/gauges.hpp"
#include "solver/archive.hpp"

namespace shatter {

// Frame times: every `every` seconds (0: only the first and the last frame).
struct OutputSchedule {
  double every = 0, endTime = 0, next = 0;
  void start() { next = every > 0 ? every : endTime; }
  // A frame is due at `time` (never at the end time: the final frame is written apart).
  bool due(double time) const { return time >= next * (1 - 1e-12) && time < endTime * (1 - 1e-12); }
  void advance() { next += every > 0 ? every : endTime; }
  // A completed run continued to a later end time: its final frame is at the old end, so the
  // next frame is the next multiple of the interval after `time`.
  void continueAfter(double time) {
    if (every > 0)
      while (next <= time * (1 + 1e-12)) next += every;
  }
};

template <int Dim>
struct RunState {
  std::vector<Gauge<Dim>> gauges;
  // Rows of (time, kinetic, internal, total), or with joints and contact (time, kinetic,
  // internal, joint, fracture, contact, total).
  std::vector<double> energy;
  int energyColumns = 4;
  // Rows of (time, the solvers' history() values), with their names.
  std::vector<std::string> historyNames;
  std::vector<double> history;
  std::vector<double> frameTimes;
  OutputSchedule schedule;
  double initialEnergy = 0;
  Eigen::Vector3d initialMomentum = Eigen::Vector3d::Zero();
  double momentumScale = 0;

  void save(ArchiveWriter& out) const {
    out.putScalar("run/next_output", schedule.next);
    out.putScalar("run/initial_energy", initialEnergy);
    out.put("run/initial_momentum", std::vector<Eigen::Vector3d>{initialMomentum});
    out.putScalar("run/momentum_scale", momentumScale);
    out.put("run/energy", energy);
    out.putScalar<std::int32_t>("run/energy_columns", energyColumns);
    if (!historyNames.empty()) out.put("run/history", history);
    out.put("run/frame_times", frameTimes);
    for (const auto& g : gauges) {
      const std::string key = "gauges/" + g.config.name;
      out.putScalar<std::int64_t>(key + "/point_id", g.pointId);
      out.put(key + "/point", std::vector<Vec<Dim>>{g.point});
      out.put(key + "/samples", g.samples);
    }
  }
  void restore(const ArchiveReader& in) {
    schedule.next = in.getScalar<double>("run/next_output");
    initialEnergy = in.getScalar<double>("run/initial_energy");
    std::vector<Eigen::Vector3d> m;
    in.get("run/initial_momentum", m);
    initialMomentum = m.at(0);
    momentumScale = in.getScalar<double>("run/momentum_scale");
    in.get("run/energy", energy);
    energyColumns =
        in.has("run/energy_columns") ? in.getScalar<std::int32_t>("run/energy_columns") : 4;
    if (in.has("run/history")) in.get("run/history", history);
    in.get("run/frame_times", frameTimes);
    for (auto& g : gauges) {
      const std::string key = "gauges/" + g.config.name;
      g.pointId = in.getScalar<std::int64_t>(key + "/point_id");
      std::vector<Vec<Dim>> point;
      in.get(key + "/point", point);
      g.point = point.at(0);
      in.get(key + "/samples", g.samples);
    }
  }
};

}  // namespace shatter
