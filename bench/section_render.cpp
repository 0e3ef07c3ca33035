// criminowl-bench render, the headline: the owl's frame time with the wood evaluated live in the
// fragment stage against the wood read from a bake (harness/owl/render.hpp OwlRenderer), each bake's
// memory, and the image error of the baked frame against the live one in display sRGB.
#include <algorithm>
#include <cmath>
#include <limits>

#include "bench/bench.hpp"
#include "harness/core/gl_context.hpp"
#include "harness/io/mesh.hpp"

#include "harness/owl/render.hpp"

namespace criminowl::bench {

namespace h = criminowl::harness;

namespace {

struct ImageError {
  double psnr = 0, mean_abs = 0, max_abs = 0;
};

// Over the pixels the owl covers in either frame (the background is the same environment lookup
// in both, and would only dilute the error): RGB in display sRGB [0, 1].
ImageError image_error(const h::Image& live_linear, const std::vector<float>& live, const h::Image& other_linear,
                       const std::vector<float>& other) {
  ImageError e;
  double sq = 0;
  size_t n = 0;
  const size_t pixels = size_t(live_linear.width) * size_t(live_linear.height);
  const int channels = live_linear.channels;
  for (size_t p = 0; p < pixels; ++p) {
    const bool covered =
        live_linear.texels[p * size_t(channels) + 3] > 0 || other_linear.texels[p * size_t(channels) + 3] > 0;
    if (!covered) continue;
    for (size_t c = 0; c < 3; ++c) {
      const double d = std::abs(double(live[p * 3 + c]) - double(other[p * 3 + c]));
      sq += d * d;
      e.mean_abs += d;
      e.max_abs = std::max(e.max_abs, d);
      ++n;
    }
  }
  if (n == 0) return e;
  e.mean_abs /= double(n);
  const double mse = sq / double(n);
  e.psnr = mse > 0 ? 10.0 * std::log10(1.0 / mse) : std::numeric_limits<double>::infinity();
  return e;
}

}  // namespace

std::vector<Table> render_section(Context& context) {
  const bool quick = context.options.quick;
  const int width = quick ? 160 : 640, height = quick ? 90 : 360, msaa = quick ? 1 : 4;
  const int repeats = context.options.repeats;
  const std::vector<int> sizes = quick ? std::vector<int>{32} : std::vector<int>{32, 64, 128, 256};
  context.gl.make_current();
  h::OwlRenderer owl(context.library);
  owl.set_mesh(owl_rest_mesh(context.options.quick));
  h::RenderParams params;
  h::RenderOptions options = owl_render_options(context.options);
  // The renderer's steps, less a bake's per-slice count ("bake: 4/32 slices").
  const auto say = [](const std::string& line) {
    if (line.rfind("bake: ", 0) == 0 && line.find(" slices") != std::string::npos) return;
    progress("render", line);
  };

  struct Frame {
    h::Image linear;
    std::vector<float> display;
    Timing time;
  };
  const auto frame = [&]() {
    Frame f;
    f.linear = owl.render(params, 0.0f, width, height, msaa);  // warm-up (JIT, texture residency)
    std::vector<double> times;
    for (int r = 0; r < repeats; ++r) {
      f.linear = owl.render(params, 0.0f, width, height, msaa);
      times.push_back(owl.times().draw);
    }
    f.time = summarize(times, "glfinish-wall");
    f.display = h::display_encode(f.linear);
    return f;
  };

  options.texture = h::TextureSource::Live;
  owl.prepare(options, params, say);
  const Frame live = frame();
  progress("render", "live " + std::to_string(width) + "x" + std::to_string(height) + ": " +
                         num(live.time.median * 1e3, 4) + " ms");

  Table t;
  t.name = "render";
  t.title = "Baked vs live: the owl's frame time, memory and image error";
  t.note = "The owl (procedural mesh, rest pose, paper preset, " + owl.describe_scene() + ") rendered " +
           std::to_string(width) + " x " + std::to_string(height) + " with " + std::to_string(msaa) +
           "x MSAA; frame time: the draw, glFinish-bracketed, median of " + std::to_string(repeats) +
           " after a warm-up frame (min..max). live_over_baked: live frame time / this frame time (> 1: the bake is "
           "faster). live: the wood's gradient analytic (woodd, the default); live (7 taps): by central differences "
           "(--wood-gradient taps), its error against the analytic frame. Error against the live frame in display sRGB "
           "[0, 1] (ACES tone map), over the pixels the owl "
           "covers: PSNR, mean and max abs (max also in 8-bit steps).";
  t.columns = {"texture", "resolution",      "format",  "layout",   "mib",     "frame_ms",     "min_ms",
               "max_ms",  "live_over_baked", "psnr_db", "mean_abs", "max_abs", "max_abs_8bit", "bake_s"};
  t.add({"live", "-", "-", "-", "0", num(live.time.median * 1e3, 4), num(live.time.min * 1e3, 4),
         num(live.time.max * 1e3, 4), "1", "inf", "0", "0", "0", "-"});
  context.figures["render:live_ms"] = live.time.median * 1e3;

  // The live wood's gradient by seven central-difference taps (the path before woodd), against
  // the analytic default: its frame time and how far its picture is from the analytic one.
  options.wood_gradient = h::WoodGradient::Taps;
  owl.prepare(options, params, say);
  const Frame taps = frame();
  options.wood_gradient = h::WoodGradient::Analytic;
  {
    const ImageError e = image_error(live.linear, live.display, taps.linear, taps.display);
    const double ratio = live.time.median / taps.time.median;
    t.add({"live (7 taps)", "-", "-", "-", "0", num(taps.time.median * 1e3, 4), num(taps.time.min * 1e3, 4),
           num(taps.time.max * 1e3, 4), num(ratio, 3), num(e.psnr, 4), num(e.mean_abs, 3), num(e.max_abs, 3),
           num(e.max_abs * 255.0, 3), "-"});
    progress("render", "live with 7 taps: " + num(taps.time.median * 1e3, 4) + " ms (analytic/taps " + num(ratio, 3) +
                           "), mean abs " + num(e.mean_abs, 3) + " from the analytic frame");
    context.figures["render:live_taps_ms"] = taps.time.median * 1e3;
    context.figures["render:live_analytic_over_taps"] = ratio;
  }

  struct Best {
    double mib = std::numeric_limits<double>::infinity();
    std::string name;
    double ratio = 0, mean_abs = 0;
  } best, closest;
  closest.mean_abs = std::numeric_limits<double>::infinity();
  for (int res : sizes) {
    for (auto format : {h::BakeFormat::Rgba8, h::BakeFormat::Rgba16f}) {
      for (bool sparse : {false, true}) {
        options.texture = h::TextureSource::Baked;
        options.bake_res = res;
        options.bake_format = format;
        options.sparse = sparse;
        owl.prepare(options, params, say);
        const Frame baked = frame();
        const ImageError e = image_error(live.linear, live.display, baked.linear, baked.display);
        const double bytes = owl.baked() ? double(owl.baked()->bytes()) : 0;
        const double ratio = live.time.median / baked.time.median;
        const std::string layout = sparse ? "sparse" : "dense";
        const std::string name = std::to_string(res) + "^3 " + h::format_name(format) + " " + layout;
        t.add({"baked", std::to_string(res), h::format_name(format), layout, mib(bytes),
               num(baked.time.median * 1e3, 4), num(baked.time.min * 1e3, 4), num(baked.time.max * 1e3, 4),
               num(ratio, 3), num(e.psnr, 4), num(e.mean_abs, 3), num(e.max_abs, 3), num(e.max_abs * 255.0, 3),
               num(owl.times().bake, 4)});
        progress("render", name + ": " + num(baked.time.median * 1e3, 4) + " ms (live/baked " + num(ratio, 3) + "), " +
                               mib(bytes) + " MiB, PSNR " + num(e.psnr, 4) + " dB, mean abs " + num(e.mean_abs, 3));
        if (e.mean_abs <= 1.0 / 255.0 && bytes / (1024.0 * 1024.0) < best.mib)
          best = {bytes / (1024.0 * 1024.0), name, ratio, e.mean_abs};
        if (e.mean_abs < closest.mean_abs) closest = {bytes / (1024.0 * 1024.0), name, ratio, e.mean_abs};
        context.figures["render:" + name + ":mib"] = bytes / (1024.0 * 1024.0);
        context.figures["render:" + name + ":ratio"] = ratio;
      }
    }
  }

  Table head;
  head.name = "render_headline";
  head.title = "Headline: the smallest bake within 1/255 mean error";
  head.note =
      "Of the bakes above, the one with the least memory whose frame stays within 1/255 mean abs error of "
      "the live frame (display sRGB, covered pixels), and its speed-up over live evaluation; when none does, "
      "the bake closest to it.";
  head.columns = {"criterion", "bake", "mib", "mean_abs", "live_over_baked"};
  if (!best.name.empty())
    head.add({"smallest within 1/255", best.name, fixed(best.mib, 2), num(best.mean_abs, 3), num(best.ratio, 3)});
  else if (!closest.name.empty())
    head.add({"none within 1/255: the lowest error", closest.name, fixed(closest.mib, 2), num(closest.mean_abs, 3),
              num(closest.ratio, 3)});
  return {t, head};
}

}  // namespace criminowl::bench
