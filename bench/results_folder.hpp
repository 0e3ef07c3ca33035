// criminowl-bench: where a run's results go, and how they get there.
//
// The default folder is ./criminowl-bench-results/<device-slug>/ in the current directory, never
// the source tree: the committed bench/results/<device>/ is written only when --out names it.
// Each run leaves run.json beside its CSVs (mode full|quick, date, device, renderer, repeats,
// environment, tables). A --quick run refuses a folder that holds a full run's results, by its
// run.json or, in a folder written before run.json existed, by summary.md's or a CSV's mode line,
// unless --force: quick figures never silently replace published ones.
//
// The files of a run appear together or not at all (harness/io/atomic_file.hpp's AtomicFileSet,
// run.json last): an error leaves the folder as it was, and takes away any folder the run made.
#pragma once

#include <filesystem>
#include <vector>

#include "bench/bench.hpp"

namespace criminowl::bench {

// ./criminowl-bench-results/<slug>/, relative to the current directory.
std::filesystem::path default_results_folder(const Device& device);

// Throws UsageError, naming `dir`, --force and --out, when `options` is a --quick run without
// --force and `dir` holds a full run's results (or a run.json that cannot be read).
void refuse_to_overwrite_full_run(const std::filesystem::path& dir, const Options& options);

// Writes each table as dir/<name>.csv, all of them into dir/summary.md, and dir/run.json;
// files of dir that this run does not produce (plots, other tables) stay as they are.
void write_results(const std::filesystem::path& dir, const std::vector<Table>& tables, const Device& device,
                   const Options& options, double seconds);

// The current time in UTC, ISO 8601: "2026-12-17T10:36:18Z".
std::string utc_now();

}  // namespace criminowl::bench
