// SPDX-License-Identifier: GPL-2.0-or-later
// vsr-bench <subcommand>|all|list [--json] [--quick] [-- google-benchmark flags]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <benchmark/benchmark.h>

#include "bench.h"

namespace vsr::bench {
namespace {

std::vector<Subcommand>& registry() {
  static std::vector<Subcommand> subs;
  return subs;
}

// Collects runs and prints one progress line per benchmark on stderr.
class Collector : public benchmark::BenchmarkReporter {
 public:
  explicit Collector(Results& results) : results_(results) {}
  bool ReportContext(const Context& /*context*/) override { return true; }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Iteration) continue;
      if (run.error_occurred) {
        std::cerr << "  " << run.benchmark_name() << ": ERROR " << run.error_message << "\n";
        errors_ = true;
        continue;
      }
      const double ns = run.GetAdjustedRealTime() * nsPerUnit(run.time_unit);
      std::map<std::string, double> counters;
      for (const auto& [k, c] : run.counters) counters[k] = c.value;
      results_.add(run.run_name.str(), ns, counters);
      std::fprintf(stderr, "  %-58s %12.1f ns\n", run.run_name.str().c_str(), ns);
    }
  }
  [[nodiscard]] bool errors() const { return errors_; }

 private:
  static double nsPerUnit(benchmark::TimeUnit u) {
    switch (u) {
      case benchmark::kNanosecond: return 1.0;
      case benchmark::kMicrosecond: return 1e3;
      case benchmark::kMillisecond: return 1e6;
      case benchmark::kSecond: return 1e9;
    }
    return 1.0;
  }
  Results& results_;
  bool errors_ = false;
};

std::string human(double ns) {
  char buf[64];
  if (ns >= 1e9) {
    std::snprintf(buf, sizeof buf, "%.3f s", ns / 1e9);
  } else if (ns >= 1e6) {
    std::snprintf(buf, sizeof buf, "%.3f ms", ns / 1e6);
  } else if (ns >= 1e3) {
    std::snprintf(buf, sizeof buf, "%.2f us", ns / 1e3);
  } else {
    std::snprintf(buf, sizeof buf, "%.1f ns", ns);
  }
  return buf;
}

int usage(int code) {
  std::ostream& os = code == 0 ? std::cout : std::cerr;
  os << "usage: vsr-bench <subcommand>|all|list [--json] [--quick] [-- <google benchmark flags>]\n"
        "subcommands:\n";
  for (const Subcommand& s : registry()) os << "  " << s.name << "  " << s.description << "\n";
  os << "--json   print one JSON object on stdout (the table goes to stderr)\n"
        "--quick  one short repetition (smoke tests; ratios are noisier). Otherwise each\n"
        "         benchmark runs 5 repetitions and the fastest counts.\n";
  return code;
}

}  // namespace

void Results::add(const std::string& name, double nsPerIteration,
                  std::map<std::string, double> counters) {
  // Repetitions of one benchmark keep their fastest run: on a shared machine the minimum is the
  // estimate least disturbed by other work.
  const auto it = entries_.find(name);
  if (it == entries_.end()) {
    order_.push_back(name);
    entries_[name] = Entry{nsPerIteration, std::move(counters)};
  } else if (nsPerIteration < it->second.ns) {
    it->second = Entry{nsPerIteration, std::move(counters)};
  }
}

double Results::ns(const std::string& name) const {
  const auto it = entries_.find(name);
  if (it == entries_.end()) throw std::out_of_range("benchmark '" + name + "' did not run");
  return it->second.ns;
}

double Results::counter(const std::string& name, const std::string& counter) const {
  const auto it = entries_.find(name);
  if (it == entries_.end()) throw std::out_of_range("benchmark '" + name + "' did not run");
  const auto c = it->second.counters.find(counter);
  if (c == it->second.counters.end()) {
    throw std::out_of_range("benchmark '" + name + "' has no counter '" + counter + "'");
  }
  return c->second;
}

bool Results::has(const std::string& name) const {
  return entries_.contains(name);
}

Ratio speedup(std::string name, std::string baseline, std::string subject, double goal) {
  return Ratio{std::move(name),
               [baseline, subject](const Results& r) { return r.ns(baseline) / r.ns(subject); },
               goal, false, "x"};
}

void pairedRatio(benchmark::State& state, const std::function<void()>& baseline,
                 const std::function<void()>& subject) {
  using Clock = std::chrono::steady_clock;
  std::vector<double> base;
  std::vector<double> subj;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    baseline();
    const auto t1 = Clock::now();
    subject();
    const auto t2 = Clock::now();
    base.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
    subj.push_back(std::chrono::duration<double, std::nano>(t2 - t1).count());
  }
  const auto median = [](std::vector<double>& v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  if (base.empty()) return;
  const double b = median(base);
  const double s = median(subj);
  state.counters["baseline_ns"] = b;
  state.counters["subject_ns"] = s;
  state.counters["ratio"] = b / s;
}

Ratio pairedSpeedup(std::string name, std::string pairedBenchmark, double goal) {
  return Ratio{std::move(name),
               [pairedBenchmark](const Results& r) { return r.counter(pairedBenchmark, "ratio"); },
               goal, false, "x"};
}

bool addSubcommand(Subcommand sub) {
  registry().push_back(std::move(sub));
  return true;
}

static int run(int argc, char** argv) {
  if (argc < 2) return usage(2);
  const std::string which = argv[1];
  if (which == "-h" || which == "--help") return usage(0);
  if (which == "list") {
    for (const Subcommand& s : registry()) std::cout << s.name << "\n";
    return 0;
  }
  bool json = false;
  bool quick = false;
  std::vector<std::string> gbArgs{argv[0]};
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json") {
      json = true;
    } else if (a == "--quick") {
      quick = true;
    } else if (a == "--") {
      for (++i; i < argc; ++i) gbArgs.emplace_back(argv[i]);
    } else {
      std::cerr << "vsr-bench: unknown option '" << a << "'\n";
      return usage(2);
    }
  }
  std::vector<const Subcommand*> chosen;
  for (const Subcommand& s : registry()) {
    if (which == "all" || s.name == which) chosen.push_back(&s);
  }
  if (chosen.empty()) {
    std::cerr << "vsr-bench: unknown subcommand '" << which << "'\n";
    return usage(2);
  }
  gbArgs.emplace_back(quick ? "--benchmark_min_time=0.05" : "--benchmark_min_time=0.2");
  gbArgs.emplace_back(quick ? "--benchmark_repetitions=1" : "--benchmark_repetitions=5");
  for (const Subcommand* s : chosen) s->registerBenchmarks();
  std::vector<char*> cargv;
  for (auto& a : gbArgs) cargv.push_back(a.data());
  int cargc = static_cast<int>(cargv.size());
  benchmark::Initialize(&cargc, cargv.data());

  Results results;
  Collector collector(results);
  std::cerr << "vsr-bench " << which << ": running benchmarks (real time per iteration)\n";
  benchmark::RunSpecifiedBenchmarks(&collector);
  benchmark::Shutdown();

  nlohmann::json out;
  out["subcommand"] = which;
  out["benchmarks"] = nlohmann::json::array();
  for (const std::string& name : results.order()) {
    out["benchmarks"].push_back({{"name", name}, {"ns_per_iteration", results.ns(name)}});
  }
  out["ratios"] = nlohmann::json::array();
  bool allMet = true;
  std::ostream& table = json ? std::cerr : std::cout;
  table << "\n" << std::string(96, '-') << "\n";
  for (const std::string& name : results.order()) {
    char line[160];
    std::snprintf(line, sizeof line, "%-70s %14s\n", name.c_str(), human(results.ns(name)).c_str());
    table << line;
  }
  table << std::string(96, '-') << "\n";
  for (const Subcommand* s : chosen) {
    for (const Ratio& r : s->ratios) {
      double value = std::nan("");
      std::string error;
      try {
        value = r.compute(results);
      } catch (const std::exception& e) {
        error = e.what();
      }
      const bool met = error.empty() && (r.lowerIsBetter ? value <= r.goal : value >= r.goal);
      allMet = allMet && met;
      char line[200];
      std::snprintf(line, sizeof line, "%-56s %10.2f%-2s goal %s %-8.2f %s\n", r.name.c_str(),
                    value, r.unit.c_str(), r.lowerIsBetter ? "<=" : ">=", r.goal,
                    error.empty() ? (met ? "met" : "NOT MET") : ("n/a: " + error).c_str());
      table << line;
      nlohmann::json j{
          {"subcommand", s->name}, {"name", r.name}, {"goal", r.goal},
          {"unit", r.unit},        {"met", met},     {"lower_is_better", r.lowerIsBetter}};
      j["value"] = std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
      if (!error.empty()) j["error"] = error;
      out["ratios"].push_back(j);
    }
    if (s->notes) {
      for (const std::string& n : s->notes()) {
        table << "  " << n << "\n";
        out["notes"].push_back(n);
      }
    }
  }
  out["all_goals_met"] = allMet;
  if (json) std::cout << out.dump(2) << "\n";
  return collector.errors() ? 1 : 0;
}

}  // namespace vsr::bench

int main(int argc, char** argv) {
  try {
    return vsr::bench::run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "vsr-bench: " << e.what() << "\n";
    return 1;
  }
}
