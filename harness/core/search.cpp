#include "harness/core/search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>

namespace criminowl::harness {

namespace {

// Scores of a batch of samples: higher is worse; negative where the sample does not count.
using Scorer = std::function<std::vector<double>(const InputSet&)>;

double unit(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1p-53; }

// A draw from the domain's ranges, before canonicalize (the climb moves these).
std::vector<double> draw(const FunctionSpec& spec, std::mt19937_64& rng) {
  const auto& ranges = spec.input_domain.ranges;
  std::vector<double> u(ranges.size());
  for (size_t k = 0; k < u.size(); ++k) u[k] = ranges[k].lo + (ranges[k].hi - ranges[k].lo) * unit(rng);
  return u;
}

// u moved by 1 to 16 float ULP (or integer steps) per coordinate, each way, inside its range.
std::vector<double> neighbour(const FunctionSpec& spec, const std::vector<double>& u, std::mt19937_64& rng) {
  const auto& ranges = spec.input_domain.ranges;
  const auto kinds = spec.input_kinds();
  std::vector<double> v = u;
  for (size_t k = 0; k < v.size(); ++k) {
    if (rng() % 4 == 0) continue;  // some coordinates stay, so a climb can follow one axis
    const int steps = 1 << int(rng() % 5);
    const bool up = (rng() & 1) != 0;
    if (kinds[k] == ScalarKind::Float) {
      float f = float(v[k]);
      for (int s = 0; s < steps; ++s) f = std::nextafter(f, up ? INFINITY : -INFINITY);
      v[k] = double(f);
    } else {
      v[k] += up ? steps : -steps;
    }
    v[k] = std::clamp(v[k], ranges[k].lo, ranges[k].hi);
  }
  return v;
}

InputSet batch(const FunctionSpec& spec, const std::vector<std::vector<double>>& draws) {
  InputSet set;
  set.components = spec.input_components();
  std::vector<double> v;
  for (const auto& u : draws) {
    v = u;
    finish_sample(spec, v.data());
    set.add(v.data(), SampleKind::Random);
  }
  return set;
}

std::string describe(const FunctionSpec& spec, const std::vector<double>& u) {
  std::vector<double> v = u;
  finish_sample(spec, v.data());
  return format_input(spec, v.data());
}

std::vector<double> finished(const FunctionSpec& spec, const std::vector<double>& u) {
  std::vector<double> v = u;
  finish_sample(spec, v.data());
  return v;
}

SearchFinding climb(const FunctionSpec& spec, const SearchOptions& options, const Scorer& score,
                    std::string objective) {
  if (spec.input_domain.ranges.empty()) throw std::invalid_argument(spec.name + " has no domain to search");
  SearchFinding finding;
  finding.function = spec.name;
  finding.objective = std::move(objective);
  const size_t budget = std::max<size_t>(options.budget, 4 * options.climbers);

  // Random sampling with the whole budget, for comparison (its own seeded draws).
  {
    std::mt19937_64 rng(options.seed ^ 0x9E3779B97F4A7C15ull);
    std::vector<std::vector<double>> draws(budget);
    for (auto& u : draws) u = draw(spec, rng);
    const std::vector<double> s = score(batch(spec, draws));
    const size_t best = size_t(std::max_element(s.begin(), s.end()) - s.begin());
    finding.random_best = std::max(0.0, s[best]);
    finding.random_input = describe(spec, draws[best]);
  }

  // A quarter of the budget on draws, ranked; then climbs from the worst.
  std::mt19937_64 rng(options.seed);
  const size_t first = budget / 4;
  std::vector<std::vector<double>> draws(first);
  for (auto& u : draws) u = draw(spec, rng);
  std::vector<double> scores = score(batch(spec, draws));
  size_t used = first;
  std::vector<size_t> order(first);
  std::iota(order.begin(), order.end(), size_t(0));
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return scores[a] > scores[b]; });
  std::vector<double> best_u = draws[order[0]];
  double best = scores[order[0]];

  struct Climber {
    std::vector<double> u;
    double score;
    int stalls = 0;
  };
  size_t next_start = 0;
  auto restart = [&](Climber& c) {
    const size_t i = order[std::min(next_start++, order.size() - 1)];
    c = {draws[i], scores[i], 0};
  };
  std::vector<Climber> climbers(std::min(options.climbers, order.size()));
  for (auto& c : climbers) restart(c);
  constexpr int kStallRounds = 3;
  while (used < budget) {
    const size_t per = std::max<size_t>(1, std::min(options.neighbours, (budget - used) / climbers.size()));
    std::vector<std::vector<double>> candidates;
    candidates.reserve(per * climbers.size());
    for (const auto& c : climbers)
      for (size_t j = 0; j < per; ++j) candidates.push_back(neighbour(spec, c.u, rng));
    const std::vector<double> s = score(batch(spec, candidates));
    used += candidates.size();
    for (size_t c = 0; c < climbers.size(); ++c) {
      size_t arg = c * per;
      for (size_t j = c * per; j < (c + 1) * per; ++j)
        if (s[j] > s[arg]) arg = j;
      if (s[arg] > climbers[c].score) {
        climbers[c] = {candidates[arg], s[arg], 0};
        if (s[arg] > best) {
          best = s[arg];
          best_u = candidates[arg];
        }
      } else if (++climbers[c].stalls >= kStallRounds) {
        restart(climbers[c]);
      }
    }
  }
  finding.found = std::max(0.0, best);
  finding.found_input = describe(spec, best_u);
  finding.found_sample = finished(spec, best_u);
  finding.evaluations = used;
  return finding;
}

}  // namespace

SearchFinding search_error(const FunctionSpec& spec, Backend backend, GpuRunner* gpu, const SearchOptions& options) {
  if (backend == Backend::Cpu64)
    throw std::invalid_argument("--search measures a backend against cpu64: not cpu64 itself");
  if (backend_is_half(backend))
    throw std::invalid_argument("--search measures float backends: not " + backend_name(backend));
  const size_t out_n = size_t(spec.output_components());
  const Scorer score = [&](const InputSet& set) {
    const std::vector<double> out = evaluate(spec, backend, set, gpu);
    const std::vector<double> ref = evaluate(spec, Backend::Cpu64, set, nullptr);
    std::vector<double> s(set.size(), -1.0);
    for (size_t i = 0; i < set.size(); ++i)
      for (size_t c = 0; c < out_n; ++c) {
        const double e = std::fabs(out[i * out_n + c] - ref[i * out_n + c]);
        if (std::isfinite(e)) s[i] = std::max(s[i], e);
      }
    return s;
  };
  return climb(spec, options, score, "abs error on " + backend_name(backend));
}

SearchFinding search_width(const FunctionSpec& spec, const SearchOptions& options) {
  const size_t out_n = size_t(spec.output_components());
  const Scorer score = [&](const InputSet& set) {
    const Envelope e = derive_envelope(spec, set);
    std::vector<double> s(set.size(), -1.0);
    for (size_t i = 0; i < set.size(); ++i) {
      if (e.flags[i] != 0) continue;  // an undecided envelope's width is a jump, not a precision
      for (size_t c = 0; c < out_n; ++c) s[i] = std::max(s[i], e.hi[i * out_n + c] - e.lo[i * out_n + c]);
    }
    return s;
  };
  return climb(spec, options, score, "derived width");
}

std::string format_search(const std::vector<SearchFinding>& findings) {
  std::ostringstream out;
  for (const auto& f : findings) {
    char line[256];
    std::snprintf(line, sizeof line, "  %s, %s: random sampling %.3g, search %.3g (%.2fx, %zu evaluations each)\n",
                  f.function.c_str(), f.objective.c_str(), f.random_best, f.found,
                  f.random_best > 0 ? f.found / f.random_best : 0.0, f.evaluations);
    out << line << "    search's worst at " << f.found_input << "\n    random's worst at " << f.random_input << "\n";
  }
  return out.str();
}

}  // namespace criminowl::harness
