// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-track-eval: the sign-correlation tracker against its peers on generated sequences with
// ground truth (docs/tracker.md).
//
//   vsr-track-eval [--json] [--plot out.png] [--per-set 20] [--frames 60] [--trackers a,b]
//                  [--sets s1,s2] [--seed 1] [--table out.md] [--json-out out.json]
//                  [--per-sequence] [--quick] [--data-dir DIR]
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <CLI/CLI.hpp>

#include "vsrover/core/error.h"
#include "vsrover/report/files.h"
#include "vsrover/report/progress.h"
#include "vsrover/trackeval/evaluation.h"
#include "vsrover/trackeval/peers.h"
#include "vsrover/trackeval/sequences.h"
#include "vsrover_app/cli.h"

namespace {

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Evaluates the sign-correlation tracker against OpenCV and ViSP trackers on "
      "generated sequences with ground truth (real textures: approach, pan/tilt, roll "
      "jolts, brightness, noise, blur)."};
  bool json = false;
  bool perSequence = false;
  bool quick = false;
  std::string plot;
  std::string table;
  std::string jsonOut;
  std::string trackers;
  std::string sets;
  std::string dataDir;
  int perSet = 20;
  int frames = 60;
  std::uint64_t seed = 1;
  double tolerance = 2.0;
  app.add_flag("--json", json, "print the results as JSON on stdout (the table goes to stderr)");
  app.add_option("--json-out", jsonOut, "also write the JSON to this file");
  app.add_option("--plot", plot, "write the PNG figure here");
  app.add_option("--table", table, "write the Markdown table here");
  app.add_flag("--per-sequence", perSequence, "include every sequence's runs in the JSON");
  app.add_option("--per-set", perSet, "sequences per set")->check(CLI::Range(1, 1000));
  app.add_option("--frames", frames, "frames per sequence")->check(CLI::Range(2, 10000));
  app.add_option("--seed", seed, "seed of the sequence set");
  app.add_option("--tolerance", tolerance, "success tolerance, pixels")->check(CLI::PositiveNumber);
  app.add_option("--trackers", trackers, "comma-separated tracker ids (default: all)");
  app.add_option("--sets", sets, "comma-separated set names (default: all)");
  app.add_option("--data-dir", dataDir,
                 "folder holding the skimage textures (or the root they "
                 "were extracted into)");
  app.add_flag("--quick", quick, "4 sequences per set, 40 frames (a smoke test)");
  if (const auto code = vsr::app::parseCommandLine(app, argc, argv)) return *code;

  return vsr::app::runMain("vsr-track-eval", [&]() -> int {
    if (quick) {
      perSet = 4;
      frames = 40;
    }
    std::vector<std::string> ids =
        trackers.empty() ? vsr::trackeval::trackerIds() : splitList(trackers);
    for (const auto& id : ids) (void)vsr::trackeval::makeTracker(id);  // unknown ids fail here
    std::vector<vsr::trackeval::SequenceSpec> specs =
        vsr::trackeval::standardSets(perSet, frames, seed);
    if (!sets.empty()) {
      const auto wanted = splitList(sets);
      const auto known = vsr::trackeval::standardSetNames();
      for (const auto& w : wanted) {
        if (std::find(known.begin(), known.end(), w) == known.end()) {
          throw vsr::InvalidArgument("unknown set '" + w + "'");
        }
      }
      std::erase_if(specs, [&](const vsr::trackeval::SequenceSpec& s) {
        return std::find(wanted.begin(), wanted.end(), s.set) == wanted.end();
      });
    }
    const vsr::trackeval::TextureLibrary textures(dataDir);
    // The outputs may not replace a texture (a file of the folder they were read from) or each
    // other.
    vsr::report::FileRoles roles;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(textures.folder(), ec)) {
      if (e.is_regular_file(ec)) roles.inputFiles.push_back(e.path());
    }
    roles.outputFiles = {jsonOut, table, plot};
    vsr::report::refuseInputOverwrite(roles);
    vsr::report::Progress progress("vsr-track-eval", specs.size() * ids.size());
    const vsr::trackeval::Evaluation e = vsr::trackeval::evaluate(
        specs, ids, textures, tolerance,
        [&](std::size_t done, std::size_t /*total*/) { progress.update(done); });
    progress.finish();
    const std::string md = vsr::trackeval::markdownTable(e);
    const nlohmann::json j = vsr::trackeval::toJson(e, perSequence);
    if (json) {
      std::cerr << md;
      std::cout << j.dump(2) << "\n";
    } else {
      std::cout << md;
    }
    if (!jsonOut.empty()) vsr::report::writeTextFile(jsonOut, j.dump(2) + "\n");
    if (!table.empty()) vsr::report::writeTextFile(table, md);
    if (!plot.empty()) vsr::trackeval::savePlot(e, plot);
    return vsr::app::kExitOk;
  });
}
