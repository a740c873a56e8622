// SPDX-License-Identifier: Apache-2.0
#include "sim/material_test.hpp"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/paths.hpp"
#include "core/units.hpp"
#include "io/material_reader.hpp"
#include "io/output_file.hpp"
#include "io/output_folder.hpp"
#include "sim/plots.hpp"
#include "sim/progress.hpp"

namespace shatter {

namespace fs = std::filesystem;

Material loadMaterial(const std::string& fileOrPreset) {
  std::error_code unreadable;  // a name too long for a path is read as a preset name and refused
  if (fs::exists(fileOrPreset, unreadable)) {
    const YAML::Node node = loadYamlFile(fileOrPreset);
    if (!node.IsMap()) throw InputError("a material file must be a YAML map", {fileOrPreset});
    const YamlReader reader(fileOrPreset);
    return readMaterial(reader, node, presetFolders(fileOrPreset));
  }
  if (fileOrPreset.find('/') != std::string::npos || fileOrPreset.ends_with(".yaml"))
    throw InputError("material file '" + fileOrPreset + "' does not exist");
  // A preset name: resolved through the library folders.
  const YamlReader reader("<command line>");
  return readMaterial(reader, YAML::Node(fileOrPreset), presetFolders("."));
}

namespace {

double option(const std::string& text, const Dimension& d, const std::string& what) {
  try {
    return parseAs(text, d);
  } catch (const std::exception& e) {
    throw InputError("--" + what + " '" + text + "': " + e.what());
  }
}

// Writes material_test.csv and summary.json into `folder`; throws OutputError on a failed write.
void writeResults(const fs::path& folder, const std::string& name, const MaterialTestOptions& o,
                  const DriverOptions& d, const Material& m,
                  const std::vector<DriverSample>& samples) {
  writeDriverCsv((folder / "material_test.csv").string(), samples);
  nlohmann::json j;
  j["material"] = name;
  j["path"] = o.path;
  j["targets"] = d.targets;
  j["rate_per_s"] = d.rate;
  j["confining_pressure_Pa"] = d.confining;
  j["samples"] = samples.size();
  double qMax = 0, pMax = 0;
  for (const auto& s : samples) qMax = std::max(qMax, s.q), pMax = std::max(pMax, s.pressure);
  double axialMin = 0;  // most compressive axial stress
  for (const auto& s : samples) axialMin = std::min(axialMin, s.sigma(0, 0));
  j["peak_von_mises_Pa"] = qMax;
  j["peak_pressure_Pa"] = pMax;
  j["peak_axial_compression_Pa"] = -axialMin;
  j["final_damage"] = samples.back().damage;
  j["final_plastic_strain"] = samples.back().epsP;
  for (const auto& c : m.citations) j["citations"].push_back(c);
  writeFileAtomically((folder / "summary.json").string(),
                      [&](std::ostream& s) { s << j.dump(2) << '\n'; });
}

}  // namespace

int runMaterialTest(const MaterialTestOptions& o) {
  DriverOptions d;
  try {
    d.path = parseLoadPath(o.path);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--path: ") + e.what());
  }
  if (o.targets.empty()) throw InputError("--to: give the target of at least one leg");
  for (const auto& t : o.targets) d.targets.push_back(option(t, dim::none, "to"));
  d.rate = option(o.rate, dim::rate, "rate");
  d.confining = option(o.pressure, dim::pressure, "pressure");
  if (!o.temperature.empty())
    d.temperature = option(o.temperature, dim::temperature, "temperature");
  d.cellSize = option(o.cellSize, dim::length, "cell-size");
  d.stepsPerLeg = o.steps;
  if (d.rate <= 0) throw InputError("--rate must be > 0 /s (got " + o.rate + ")");
  if (!o.temperature.empty() && !(d.temperature > 0))
    throw InputError("--temperature is absolute and must be > 0 K (got " + o.temperature + ")");
  if (d.cellSize <= 0) throw InputError("--cell-size must be > 0 m");
  if (d.path == LoadPath::Triaxial && d.confining <= 0)
    throw InputError("--path triaxial needs --pressure > 0 (the confining pressure)");
  if (d.path != LoadPath::Triaxial && d.confining != 0)
    throw InputError("--pressure is the confinement of --path triaxial only");

  const Material m = loadMaterial(o.material);
  const std::string name = m.name.empty() ? fs::path(o.material).stem().string() : m.name;
  if (const std::string why = whyNotFolderName(name); o.outDir.empty() && !why.empty())
    throw InputError("the material's name gives the output folder: " + why + "; use --out");
  const fs::path out = o.outDir.empty() ? fs::path("runs") / ("material-" + name + "-" + o.path)
                                        : folderPath(o.outDir);
  // The results go to a new folder renamed to `out` at the end, so `out` is never the current
  // folder or one above it.
  if (isCurrentOrAbove(out))
    throw InputError("--out '" + out.string() +
                     "' is the current folder or holds it; material-test writes a new folder");
  if (fs::exists(out) && (!fs::is_directory(out) || !fs::is_empty(out))) {
    if (!o.force)
      throw InputError("output folder '" + out.string() +
                       "' exists and is not empty; choose another --out or add --force");
    checkReplaceable(out, {"summary.json", "material_test.csv"});
  }

  // Progress on stderr at the cadence of a run's (sim/progress.hpp): a long test is never silent.
  const bool tty = isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  bool printed = false;
  d.progress = [&](long done, long total) {
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last).count() <= (tty ? 0.5 : 10.0)) return;
    const double wall = std::chrono::duration<double>(now - start).count();
    std::fprintf(stderr, "%smaterial-test: step %ld of %ld (%.1f %%)  ETA %s%s", tty ? "\r" : "",
                 done, total, 100.0 * done / total,
                 formatDuration(wall * (total - done) / done).c_str(), tty ? "   " : "\n");
    last = now;
    printed = true;
  };
  const auto samples = drivePoint(m, d);  // before touching the output folder
  if (printed && tty) std::fprintf(stderr, "\n");

  // A folder of this process only: a sibling of `out` that did not exist before.
  std::string tmpName = out.filename().string();
  tmpName.insert(tmpName.begin(), '.');
  tmpName += ".tmp-" + std::to_string(getpid());
  const fs::path tmp = out.parent_path() / tmpName;
  if (!out.parent_path().empty()) fs::create_directories(out.parent_path());
  if (!fs::create_directory(tmp))
    throw InputError("cannot make the temporary folder '" + tmp.string() + "': it exists");
  try {
    writeResults(tmp, name, o, d, m, samples);
    if (fs::exists(out)) fs::remove_all(out);
    fs::rename(tmp, out);
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(tmp, ignored);
    throw;
  }

  double qMax = 0, pMax = 0;
  for (const auto& s : samples) qMax = std::max(qMax, s.q), pMax = std::max(pMax, s.pressure);
  if (o.plots) {
    const std::string script = dataFolder() + "/scripts/plot_material.py";
    if (runPython(script, {out.string()}) != 0)
      std::cerr << "warning: plotting failed (/usr/bin/python3 " << script << " " << out.string()
                << ")\n";
  }
  std::cerr << name << ", " << o.path << ": " << samples.size() << " samples, peak von Mises "
            << qMax / 1e6 << " MPa, peak pressure " << pMax / 1e6 << " MPa, final damage "
            << samples.back().damage << "; output in " << out.string() << '\n';
  return 0;
}

}  // namespace shatter
