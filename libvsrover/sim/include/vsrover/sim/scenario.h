// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Scenario files: a YAML description of a simulated run (terrain, textures, features, the
/// designated feature point, start pose, disturbances, rover and camera parameters, seed).
/// docs/simulator.md documents every field; data/scenarios/ holds the shipped ones.
///
/// Every field but `name` and `target` is optional and keeps its documented default. Unknown
/// fields, values of the wrong type and out-of-range values are errors (vsr::ConfigError) that
/// name the file, the line and the field, e.g.
///
///     ledge_8m.yaml:12: field 'features[0].size' must be a list, got '2'
///
/// Texture files are looked up when the scenario is read (DataPath::standard() with the
/// scenario's folder first), so a missing file is reported with its line too.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "vsrover/core/data_path.h"
#include "vsrover/sim/simulator.h"
#include "vsrover/sim/world.h"

namespace vsr::sim {

/// The nominal drive of a scenario, used by the truth-guided driver (vsr-sim render,
/// vsr-bench sim): drive toward the target at `speed`, stop `stopDistance` short of it.
struct RouteSpec {
  double speed = 0.07;  ///< Forward speed (m/s, > 0). Default 0.07 (the paper's 7 cm/s).
  double stopDistance =
      2.0;  ///< Stop when the body origin is this close to the target (m, >= 0). Default 2.
  double controlRate = 10.0;  ///< Commands and frames per second (0.1 .. 100). Default 10.
  double maxTime = 900.0;     ///< Give up after this many simulated seconds (> 0). Default 900.
  double panOffsetDeg =
      0.0;  ///< Approach keeping the target this far off the nose (deg, -80 .. 80).

  /// \throws vsr::InvalidArgument naming the field.
  void validate() const;
};

/// A parsed scenario.
struct Scenario {
  std::string name;            ///< Short name (required).
  std::string description;     ///< One line on what it tests.
  std::string paper;           ///< The paper's corresponding result, if any (informative).
  std::filesystem::path file;  ///< File it was read from (empty when parsed from text).
  std::uint64_t seed = 1;      ///< Seed of everything random (rocks, relief, noise).
  WorldSpec world;             ///< Terrain, materials, features, sun.
  TargetSpec target;           ///< Designated feature point (required).
  SimulatorOptions sim;        ///< Rover, head, cameras, lighting, renderer, start pose.
  RouteSpec route;             ///< Nominal drive.
  DataPath dataPath;           ///< Where its texture files were found.

  /// \throws vsr::InvalidArgument naming the field.
  void validate() const;
};

/// Reads a scenario file. \throws vsr::IoError when it cannot be read; vsr::ConfigError naming
/// the file, line and field for anything wrong inside (including a missing texture file).
Scenario loadScenario(const std::filesystem::path& file);

/// Parses scenario YAML text; \p source names it in messages, \p baseDir (may be empty) is
/// searched first for texture files.
Scenario parseScenario(const std::string& text, const std::string& source = "<string>",
                       const std::filesystem::path& baseDir = {});

}  // namespace vsr::sim
