// criminowl harness: worst-case search (`criminowl check NAME --search N`).
//
// Random sampling finds a function's typical error; its worst sits in small regions that a million
// random draws rarely hit. search_error and search_width hill-climb instead, within a budget of
// evaluations: a quarter of it on seeded random draws from the domain, then, from the worst few of
// those, moves of 1 to 16 float ULP per coordinate, keeping a move that raises the score and
// restarting from the next worst draw when a climb stalls. The moves are made before the domain's
// canonicalize (as make_inputs draws), so every candidate is a valid sample of the domain.
//
// Each finding also holds what random sampling with the same budget found, from its own seeded
// draws: the comparison that says whether the climb was worth its evaluations.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "harness/core/engine.hpp"

namespace criminowl::harness {

struct SearchOptions {
  size_t budget = 100000;  // evaluations of the function (on the backend, and of cpu64 or the envelope)
  uint64_t seed = 1;
  size_t climbers = 8;     // climbs at once, each from one of the worst random draws
  size_t neighbours = 64;  // candidates per climber and round
};

struct SearchFinding {
  std::string function;
  std::string objective;   // "abs error on gl" or "derived width"
  double random_best = 0;  // the largest score of budget seeded random samples
  std::string random_input;
  double found = 0;  // the largest score the climb found, within the same budget
  std::string found_input;
  std::vector<double> found_sample;  // its input components
  size_t evaluations = 0;
};

// The largest abs error against cpu64 of `backend` (not cpu64; a GPU backend needs `gpu`).
SearchFinding search_error(const FunctionSpec& spec, Backend backend, GpuRunner* gpu, const SearchOptions& options);
// The largest width of the derived envelope (Tolerance::derived()) at a decided sample.
SearchFinding search_width(const FunctionSpec& spec, const SearchOptions& options);

// One line per finding: the objective, random sampling's best and the climb's, with their inputs.
std::string format_search(const std::vector<SearchFinding>& findings);

}  // namespace criminowl::harness
