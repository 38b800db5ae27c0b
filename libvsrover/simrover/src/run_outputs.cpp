// SPDX-License-Identifier: GPL-2.0-or-later
#include "run_outputs.h"

#include <filesystem>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "run_report.h"
#include "telemetry_rows.h"

#include "vsrover/control/control_yaml.h"
#include "vsrover/report/files.h"

namespace vsr::simrover {

std::vector<std::filesystem::path> runOutputFiles(const RunOptions& options) {
  std::vector<std::filesystem::path> files;
  if (options.out.empty()) return files;
  for (const char* name :
       {"summary.json", "telemetry.csv", "options.yaml", "calibration.yaml", "report.md"}) {
    files.push_back(options.out / name);
  }
  if (options.plots) {
    for (const char* name :
         {"trajectory.png", "correlation.png", "range.png", "image_track.png", "commands.png"}) {
      files.push_back(options.out / name);
    }
  }
  return files;
}

void writeRunOutputs(const RunRecord& run, const PlotContext& plot,
                     const std::function<report::RgbImage()>& map) {
  const std::filesystem::path& out = run.options.out;
  std::filesystem::create_directories(out);
  report::writeTextFile(out / "summary.json", run.summary.toJson().dump(2) + "\n");
  writeTelemetryCsv(out / "telemetry.csv", run.rows);
  YAML::Emitter yo;
  config::write(yo, run.options.servo);
  report::writeTextFile(out / "options.yaml", "# vsr-sim run: controller options (preset " +
                                                  run.options.preset + ")\n" + yo.c_str() + "\n");
  report::writeTextFile(out / "calibration.yaml", run.calibration.toYaml());
  report::writeTextFile(out / "report.md", markdownReport(run.summary, run.scenario, run.options));
  if (run.options.plots) writePlots(out, plot, run.rows, map());
}

}  // namespace vsr::simrover
