// SPDX-License-Identifier: Apache-2.0
#include "sim/checkpoint.hpp"

#include <cmath>

#include "core/range.hpp"
#include "io/hdf5_archive.hpp"

namespace shatter {

namespace {

// The clock a resumed run starts from: a time that is finite and not negative, a next step that
// is finite and positive, a step count that is not negative.
void checkClock(const Hdf5Reader& in) {
  const auto time = in.getScalar<double>("clock/time");
  const auto dt = in.getScalar<double>("clock/dt");
  const auto steps = in.getScalar<std::int64_t>("clock/steps");
  if (!(std::isfinite(time) && time >= 0))
    in.refuse("clock/time is " + formatNumber(time) + ", not a time >= 0 s");
  if (!(std::isfinite(dt) && dt > 0))
    in.refuse("clock/dt is " + formatNumber(dt) + ", not a step > 0 s");
  if (steps < 0) in.refuse("clock/steps is " + std::to_string(steps) + ", not a count");
}

}  // namespace

template <int Dim>
void writeCheckpoint(const std::string& path, const Config& cfg, const Simulation<Dim>& sim,
                     const RunState<Dim>& rs) {
  Hdf5Writer out(path);
  out.putScalar("meta/format_version", kCheckpointFormat);
  out.putScalar<std::int64_t>("meta/dimension", Dim);
  out.putText("meta/deck_hash", cfg.deckHash());
  out.putText("meta/version", SHATTER_VERSION);
  sim.save(out);
  rs.save(out);
  out.commit();
}

template <int Dim>
void readCheckpoint(const std::string& path, const Config& cfg, Simulation<Dim>& sim,
                    RunState<Dim>& rs) {
  const Hdf5Reader in(path);
  if (!in.has("meta/format_version"))
    throw InputError("checkpoint " + path + " is not a Shatter checkpoint");
  const auto format = in.getScalar<std::int64_t>("meta/format_version");
  if (format != kCheckpointFormat)
    throw InputError("checkpoint " + path + " has format version " + std::to_string(format) +
                     "; this shatter reads version " + std::to_string(kCheckpointFormat));
  in.verifyAll();
  const auto dim = in.getScalar<std::int64_t>("meta/dimension");
  if (dim != Dim)
    throw InputError("checkpoint " + path + " holds a " + std::to_string(dim) +
                     "D run; the deck is " + std::to_string(Dim) + "D");
  if (in.getText("meta/deck_hash") != cfg.deckHash())
    throw InputError("checkpoint " + path +
                     " was written by a different deck or with different material presets; "
                     "resume needs the same deck and presets");
  checkClock(in);
  sim.restore(in);
  rs.restore(in);
}

#define SHATTER_CHECKPOINT(D)                                                               \
  template void writeCheckpoint<D>(const std::string&, const Config&, const Simulation<D>&, \
                                   const RunState<D>&);                                     \
  template void readCheckpoint<D>(const std::string&, const Config&, Simulation<D>&, RunState<D>&);
SHATTER_CHECKPOINT(1)
SHATTER_CHECKPOINT(2)
SHATTER_CHECKPOINT(3)
#undef SHATTER_CHECKPOINT

}  // namespace shatter
