// criminowl_bench_cpu: throughput of the C++ mirror as a real CPU path (baking without GL uses it):
// gradient noise, fbm and the wood composite in Msamples/s, float and double, single-threaded and
// on all cores, scalar and through the batch entry point. Google Benchmark; the summary at the
// end prints the figures next to the targets of the noise issue (2-core machine, single thread):
// scalar float gradientnoise >= 35 Msamples/s, batch float >= 70 Msamples/s.
//
//   criminowl_bench_cpu [--quick] [Google Benchmark flags, e.g. --benchmark_filter=noise]
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "bench/cpu_kernels.hpp"

namespace {

using namespace criminowl::bench_kernels;

// Captures each run's items/s for the summary against the targets.
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  SummaryReporter() : ConsoleReporter(OO_Tabular) {}  // no colour codes: results are kept as text
  std::map<std::string, double> rate;  // name -> Msamples/s
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& run : runs) {
      if (run.run_type != Run::RT_Iteration && run.aggregate_name != "median") continue;
      const auto it = run.counters.find("items_per_second");
      if (it != run.counters.end()) rate[run.benchmark_name()] = double(it->second) / 1e6;
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  bool quick = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) quick = true;
    else args.push_back(argv[i]);
  }
  const double min_time = quick ? 0.05 : 0.5;
  const auto add = [&](const char* name, void (*fn)(benchmark::State&)) {
    benchmark::RegisterBenchmark(name, fn)->MinTime(min_time)->UseRealTime()->Threads(1);
    benchmark::RegisterBenchmark(name, fn)->MinTime(min_time)->UseRealTime()->Threads(cores);
  };
  add("noise/scalar/float", noise_scalar<float>);
  add("noise/scalar/double", noise_scalar<double>);
  add("noise/batch/float", noise_batch<float>);
  add("noise/batch/double", noise_batch<double>);
  add("fbm6/scalar/float", fbm6_scalar<float>);
  add("fbm6/scalar/double", fbm6_scalar<double>);
  add("wood/scalar/float", wood_scalar<float>);
  add("wood/scalar/double", wood_scalar<double>);
  int count = int(args.size());
  benchmark::Initialize(&count, args.data());
  SummaryReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);

  auto find = [&](const std::string& prefix) {
    for (const auto& [name, value] : reporter.rate)
      if (name.rfind(prefix, 0) == 0 && name.find("threads:1") != std::string::npos) return value;
    return 0.0;
  };
  const double scalar = find("noise/scalar/float"), batch = find("noise/batch/float");
  std::printf("\nsummary (single thread, %d cores on this machine):\n", cores);
  std::printf("  scalar float gradientnoise: %7.1f Msamples/s  (target >= 35): %s\n", scalar, scalar >= 35 ? "met" : "NOT met");
  std::printf("  batch  float gradientnoise: %7.1f Msamples/s  (target >= 70): %s\n", batch, batch >= 70 ? "met" : "NOT met");
  benchmark::Shutdown();
  return 0;
}
