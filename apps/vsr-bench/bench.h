// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// vsr-bench: one benchmark program, one subcommand per subsystem (`vsr-bench correlator`,
/// `vsr-bench tracker`, ...). A subcommand registers Google Benchmark functions and the ratios
/// it reports; every speed goal is a ratio between two benchmarks measured in the same run, never
/// an absolute time.
///
/// Adding a subcommand: write bench_<name>.cpp with
/// \code
///   static const bool registered = vsr::bench::addSubcommand({
///       "name", "one-line description",
///       [] { benchmark::RegisterBenchmark("name/case", &fn); },
///       {vsr::bench::speedup("faster than X", "name/x", "name/case", 10.0)}});
/// \endcode
/// and add it to apps/vsr-bench/CMakeLists.txt.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

namespace vsr::bench {

/// Measurements of one run: real time per iteration (ns) and user counters, by benchmark name.
class Results {
 public:
  void add(const std::string& name, double nsPerIteration, std::map<std::string, double> counters);
  /// ns per iteration of \p name; throws std::out_of_range naming it when it did not run.
  [[nodiscard]] double ns(const std::string& name) const;
  /// Counter \p counter of \p name (its value as Google Benchmark reported it).
  [[nodiscard]] double counter(const std::string& name, const std::string& counter) const;
  [[nodiscard]] bool has(const std::string& name) const;
  [[nodiscard]] const std::vector<std::string>& order() const { return order_; }

 private:
  struct Entry {
    double ns = 0.0;
    std::map<std::string, double> counters;
  };
  std::map<std::string, Entry> entries_;
  std::vector<std::string> order_;
};

/// A derived figure with a goal: value = compute(results), met when value >= goal (or <= goal
/// when lowerIsBetter).
struct Ratio {
  std::string name;
  std::function<double(const Results&)> compute;
  double goal = 0.0;
  bool lowerIsBetter = false;
  std::string unit = "x";
};

/// Ratio "baseline time / subject time": how many times faster \p subject is than \p baseline.
Ratio speedup(std::string name, std::string baseline, std::string subject, double goal);

/// Runs \p baseline and \p subject alternately, once each per iteration, timing every call,
/// and sets the counters `baseline_ns` and `subject_ns` (medians) and `ratio` (baseline /
/// subject). Both see the same machine load, so on a shared machine the ratio is steadier than
/// one taken from two separately timed benchmarks.
void pairedRatio(benchmark::State& state, const std::function<void()>& baseline,
                 const std::function<void()>& subject);

/// A goal on the `ratio` counter of a pairedRatio() benchmark.
Ratio pairedSpeedup(std::string name, std::string pairedBenchmark, double goal);

/// One subcommand.
struct Subcommand {
  std::string name;
  std::string description;
  std::function<void()> registerBenchmarks;
  std::vector<Ratio> ratios;
  /// Extra lines printed under the table (e.g. the kernel in use), optional.
  std::function<std::vector<std::string>()> notes;
};

/// Registers a subcommand; returns true (for static initialisation).
bool addSubcommand(Subcommand sub);

}  // namespace vsr::bench
