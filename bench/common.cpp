// criminowl-bench: timing, formatting and tables shared by the sections.
#include <epoxy/gl.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <utility>

#include "bench/bench.hpp"
#include "harness/owl/owl_mesh.hpp"
#include "harness/owl/render.hpp"

namespace criminowl::bench {

void Table::add(std::vector<std::string> row) {
  if (row.size() != columns.size())
    throw std::logic_error("table " + name + ": a row of " + std::to_string(row.size()) + " fields for " +
                           std::to_string(columns.size()) + " columns");
  rows.push_back(std::move(row));
}

Timing summarize(std::vector<double> seconds, std::string clock) {
  Timing t;
  t.clock = std::move(clock);
  t.runs = int(seconds.size());
  if (seconds.empty()) return t;
  std::sort(seconds.begin(), seconds.end());
  const size_t n = seconds.size();
  t.median = n % 2 ? seconds[n / 2] : 0.5 * (seconds[n / 2 - 1] + seconds[n / 2]);
  t.min = seconds.front();
  t.max = seconds.back();
  return t;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

GpuTimes time_gpu(const std::function<void()>& work, int warmup, int repeats) {
  for (int i = 0; i < warmup; ++i) work();
  glFinish();
  GLuint query = 0;
  glGenQueries(1, &query);
  std::vector<double> wall, gpu;
  bool valid = true;
  for (int i = 0; i < std::max(1, repeats); ++i) {
    const auto start = std::chrono::steady_clock::now();
    glBeginQuery(GL_TIME_ELAPSED, query);
    work();
    glEndQuery(GL_TIME_ELAPSED);
    glFinish();
    wall.push_back(seconds_since(start));
    GLuint64 ns = 0;
    glGetQueryObjectui64v(query, GL_QUERY_RESULT, &ns);
    if (ns < 1000) valid = false;
    gpu.push_back(double(ns) * 1e-9);
  }
  glDeleteQueries(1, &query);
  GpuTimes t;
  t.query = summarize(gpu, "timer-query");
  t.wall = summarize(wall, "glfinish-wall");
  t.query_valid = valid;
  return t;
}

Timing time_wall(const std::function<void()>& work, int warmup, int repeats) {
  for (int i = 0; i < warmup; ++i) work();
  std::vector<double> wall;
  for (int i = 0; i < std::max(1, repeats); ++i) {
    const auto start = std::chrono::steady_clock::now();
    work();
    wall.push_back(seconds_since(start));
  }
  return summarize(wall, "wall");
}

void progress(const std::string& section, const std::string& text) {
  std::cerr << "bench: " << section << ": " << text << std::endl;
}

std::string num(double v, int significant) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", significant, v);
  return buf;
}

std::string fixed(double v, int digits) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

Table headline_table(const std::map<std::string, double>& figures) {
  Table t;
  t.name = "headline";
  t.title = "Headline comparisons";
  t.note =
      "From the tables above. Prefilter: the worst mip's mean relative error and the pass's time, on the studio "
      "environment and with a small sun added. Memory: the "
      "rgba16f bake's GPU memory, sparse (the 4^3 bricks the surface touches, in 5^3 slots whose apron is shared with "
      "the next brick, and the indirection) "
      "against dense; ratio = b / a. CPU noise: one thread, both built alike in one program (cpu_noise_peers); "
      "ratio = the median of the per-round ratios.";
  t.columns = {"measure", "a", "a_value", "b", "b_value", "ratio"};
  const auto find = [&](const std::string& key, double& v) {
    const auto it = figures.find(key);
    if (it == figures.end()) return false;
    v = it->second;
    return true;
  };
  // Filtered and MIS importance sampling at 64 samples against plain at 1024, on the environment and
  // with the benchmark's small sun added (bench/section_ibl.cpp).
  for (const auto& [where, key] : {std::pair<const char*, std::string>{"", "ibl:prefilter:"},
                                   std::pair<const char*, std::string>{" + sun", "ibl:prefilter:sun:"}}) {
    double pe = 0, pt = 0;
    if (!find(key + "plain:1024:mean_rel", pe) || !find(key + "plain:1024:ms", pt)) continue;
    for (const auto& [method, label] : {std::pair<const char*, const char*>{"filtered", "filtered IS"},
                                        std::pair<const char*, const char*>{"mis", "MIS (GGX + lamps)"}}) {
      double e = 0, ms = 0;
      if (!find(key + method + ":64:mean_rel", e) || !find(key + method + ":64:ms", ms)) continue;
      t.add({std::string("prefilter mean rel error") + where, "plain IS, 1024 samples", num(pe, 3),
             std::string(label) + ", 64 samples", num(e, 3), num(e / pe, 3)});
      t.add({std::string("prefilter ms") + where, "plain IS, 1024 samples", num(pt, 4),
             std::string(label) + ", 64 samples", num(ms, 4), num(ms / pt, 3)});
    }
  }
  for (const char* flags : {"-O3", "-O3 -march=native"}) {
    const std::string key = std::string("cpu:peers:") + flags + ":";
    double fnl = 0;
    if (!find(key + "fastnoiselite:rate", fnl)) continue;
    for (const char* path : {"scalar", "batch"}) {
      double rate = 0, ratio = 0;
      if (find(key + path + ":rate", rate) && find(key + path + ":ratio", ratio))
        t.add({std::string("CPU Perlin 3D Msamples/s, ") + flags + ", " + path, "FastNoiseLite", num(fnl, 3),
               std::string("gradientnoise") + (std::string(path) == "batch" ? "_batch" : ""), num(rate, 3),
               num(ratio, 3)});
    }
  }
  for (int res : {32, 64, 128, 256}) {
    double dense = 0, sparse = 0;
    const std::string key = "bake:" + std::to_string(res) + ":rgba16f:";
    if (find(key + "dense:mib", dense) && find(key + "sparse:mib", sparse))
      t.add({"bake MiB at " + std::to_string(res) + "^3 rgba16f", "dense", fixed(dense, 2), "sparse", fixed(sparse, 2),
             num(sparse / dense, 3)});
  }
  return t;
}

const harness::MorphMesh& owl_rest_mesh(bool quick) {
  static const harness::MorphMesh mesh = [quick] {
    harness::OwlOptions options;
    options.frames = 1;
    if (quick) options.triangles = 6000;
    return harness::generate_owl(options);
  }();
  return mesh;
}

harness::RenderOptions owl_render_options(const Options& run) {
  harness::RenderOptions options;
  options.env = run.env;
  if (run.quick) {
    options.ibl.face_size = 32;
    options.ibl.prefilter_mips = 4;
    options.ibl.prefilter_samples = 64;
    options.ibl.irradiance_size = 8;
    options.ibl.irradiance_source_size = 8;
    options.ibl.lut_size = 32;
    options.ibl.lut_samples = 1024;
    options.ao_settings.directions = 16;
    options.ao_settings.map_size = 64;
  }
  return options;
}

std::string mib(double bytes) { return fixed(bytes / (1024.0 * 1024.0), 2); }

}  // namespace criminowl::bench
