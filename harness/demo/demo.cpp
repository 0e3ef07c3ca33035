#include "harness/demo/demo.hpp"

#include <epoxy/gl.h>
// epoxy first: GLFW must not include a GL header of its own.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <nlohmann/json.hpp>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <ostream>
#include <utility>
#include <vector>

#include "harness/demo/demo_panel.hpp"
#include "harness/demo/frame_budget.hpp"
#include "harness/core/gl_context.hpp"
#include "harness/core/gl_context_glfw.hpp"
#include "harness/io/image_io.hpp"
#include "harness/core/shader.hpp"

namespace criminowl::harness {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// GLFW on Linux needs an X11 (or Wayland) display; without one glfwInit's own message is cryptic.
bool has_display() {
#if defined(__linux__)
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (x11 && *x11) || (wayland && *wayland);
#else
  return true;
#endif
}

std::vector<std::string> find_hdris(const std::string& data_dir) {
  std::vector<std::string> found;
  if (data_dir.empty()) return found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(fs::path(data_dir) / "hdri", ec)) {
    const auto ext = entry.path().extension().string();
    if (entry.is_regular_file(ec) && (ext == ".exr" || ext == ".hdr")) found.push_back(entry.path().string());
  }
  std::sort(found.begin(), found.end());
  return found;
}

// The window content of the back buffer (what the owl drew, before the panel), as PNG.
void save_screenshot(const std::string& path, int width, int height) {
  std::vector<unsigned char> rgb(size_t(width) * size_t(height) * 3);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  // GL's rows are bottom up, an image's top down.
  std::vector<float> image(rgb.size());
  const size_t row = size_t(width) * 3;
  for (size_t y = 0; y < size_t(height); ++y)
    for (size_t i = 0; i < row; ++i) image[y * row + i] = float(rgb[(size_t(height) - 1 - y) * row + i]) / 255.0f;
  write_png(path, width, height, 3, image.data());
}

// Mouse and keys between two frames; GLFW calls back through the window's user pointer.
struct Input {
  double scroll = 0;
  bool toggle_play = false, toggle_panel = false;
  bool ui = false;
  bool dragging = false;
  double last_x = 0, last_y = 0;
};

bool ui_wants_mouse(const Input& input) { return input.ui && ImGui::GetIO().WantCaptureMouse; }
bool ui_wants_keyboard(const Input& input) { return input.ui && ImGui::GetIO().WantCaptureKeyboard; }

void install_callbacks(GLFWwindow* window, Input& input) {
  glfwSetWindowUserPointer(window, &input);
  glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) {
    auto& in = *static_cast<Input*>(glfwGetWindowUserPointer(w));
    if (!ui_wants_mouse(in)) in.scroll += dy;
  });
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
    auto& in = *static_cast<Input*>(glfwGetWindowUserPointer(w));
    if (action != GLFW_PRESS || ui_wants_keyboard(in)) return;
    if (key == GLFW_KEY_SPACE) in.toggle_play = true;
    if (key == GLFW_KEY_TAB) in.toggle_panel = true;
    if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(w, GLFW_TRUE);
  });
}

// Left drag orbits (degrees per pixel), the wheel scales the distance.
void apply_mouse(GLFWwindow* window, Input& input, CameraParams& camera) {
  constexpr double kDegreesPerPixel = 0.4;
  double x = 0, y = 0;
  glfwGetCursorPos(window, &x, &y);
  const bool down = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  if (!down) input.dragging = false;
  if (down && !input.dragging && !ui_wants_mouse(input)) {
    input.dragging = true;
    input.last_x = x;
    input.last_y = y;
  }
  if (input.dragging) {
    camera.azimuth = float(std::remainder(camera.azimuth - (x - input.last_x) * kDegreesPerPixel, 360.0));
    camera.elevation = std::clamp(float(camera.elevation + (y - input.last_y) * kDegreesPerPixel), -89.0f, 89.0f);
    input.last_x = x;
    input.last_y = y;
  }
  if (input.scroll != 0) {
    camera.distance = std::clamp(float(camera.distance * std::pow(0.9, input.scroll)), 0.2f, 5.0f);
    input.scroll = 0;
  }
}

// Dear ImGui's context and its GLFW and OpenGL3 backends, shut down in reverse order.
class ImGuiSession {
 public:
  explicit ImGuiSession(GLFWwindow* window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the working directory
    ImGui::StyleColorsDark();
    // true: ImGui installs its callbacks and chains the ones set before (install_callbacks).
    glfw_ = ImGui_ImplGlfw_InitForOpenGL(window, true);
    gl_ = glfw_ && ImGui_ImplOpenGL3_Init("#version 330 core");
    if (!gl_) {
      shutdown();
      throw DemoError("Dear ImGui: the GLFW or OpenGL3 backend did not initialise");
    }
  }
  ~ImGuiSession() { shutdown(); }
  ImGuiSession(const ImGuiSession&) = delete;
  ImGuiSession& operator=(const ImGuiSession&) = delete;

 private:
  void shutdown() {
    if (gl_) ImGui_ImplOpenGL3_Shutdown();
    if (glfw_) ImGui_ImplGlfw_Shutdown();
    if (ImGui::GetCurrentContext()) ImGui::DestroyContext();
    gl_ = glfw_ = false;
  }
  bool glfw_ = false, gl_ = false;
};

// GL_TIME_ELAPSED around the draw, read one frame later so that it never stalls.
class GpuTimer {
 public:
  GpuTimer() { glGenQueries(1, &query_); }
  ~GpuTimer() { glDeleteQueries(1, &query_); }
  GpuTimer(const GpuTimer&) = delete;
  GpuTimer& operator=(const GpuTimer&) = delete;
  void begin() { glBeginQuery(GL_TIME_ELAPSED, query_); }
  void end() {
    glEndQuery(GL_TIME_ELAPSED);
    pending_ = true;
  }
  // Milliseconds of the last finished query, or `previous` while it is not available.
  double read(double previous) {
    if (!pending_) return previous;
    GLint available = 0;
    glGetQueryObjectiv(query_, GL_QUERY_RESULT_AVAILABLE, &available);
    if (!available) return previous;
    GLuint64 ns = 0;
    glGetQueryObjectui64v(query_, GL_QUERY_RESULT, &ns);
    pending_ = false;
    return double(ns) * 1e-6;
  }
  bool pending() const { return pending_; }

 private:
  GLuint query_ = 0;
  bool pending_ = false;
};

// The window with its GL context; vsync only when nobody counts frames.
std::unique_ptr<GlContext> open_window(const DemoOptions& options, std::ostream& log) {
  if (!options.screenshot.empty() && options.frames <= 0) throw DemoError("--screenshot needs --frames N");
  if (!has_display()) throw DemoError("demo: no display (set DISPLAY or run under xvfb-run)");
  std::unique_ptr<GlContext> context;
  try {
    context = create_window_context(options.width, options.height, "criminowl demo");
  } catch (const ContextError& e) {
    throw DemoError(std::string("demo: no window: ") + e.what() + " (set DISPLAY or run under xvfb-run)");
  }
  glfwSwapInterval(options.frames > 0 ? 0 : 1);
  log << "demo: " << context->describe() << '\n';
  return context;
}

DemoState initial_state(const DemoOptions& options, const OwlRenderer& owl) {
  DemoState state;
  state.params = options.params;
  state.options = state.prepared = options.render;
  state.targets = std::max<size_t>(owl.mesh().target_count(), 1);
  state.frame = std::clamp(options.frame, 0.0f, float(state.targets - 1));
  state.playing = options.play && options.frames <= 0;  // --frames: deterministic, paused
  state.show_panel = options.ui;
  state.params_path = options.params_path;
  state.hdris = find_hdris(demo_data_dir());
  select_environment(state, options.render.env);
  return state;
}

// A prepare after the first: its errors go to the panel and the renderer back to what worked.
void prepare_or_revert(OwlRenderer& owl, DemoState& state, const OwlRenderer::Progress& progress) {
  state.needs_prepare = false;
  try {
    owl.prepare(state.options, state.params, progress);
    state.prepared = state.options;
  } catch (const std::exception& e) {
    state.message = e.what();
    state.options = state.prepared;
    select_environment(state, state.prepared.env);
    owl.prepare(state.options, state.params, progress);
  }
  state.scene = owl.describe_scene();
}

// The panel, the mouse and keys, the animation clock (dt: seconds since the last frame).
void update(GLFWwindow* window, Input& input, DemoState& state, bool ui, double dt, double& animation_time) {
  if (ui) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    if (state.show_panel) draw_panel(state);
  }
  apply_mouse(window, input, state.params.camera);
  if (std::exchange(input.toggle_play, false)) state.playing = !state.playing;
  if (std::exchange(input.toggle_panel, false)) state.show_panel = !state.show_panel && ui;
  if (state.playing) {
    animation_time += dt * double(state.speed);
    state.frame = frame_at_time(animation_time, state.targets);
  } else {
    animation_time = state.frame / kOwlFramesPerSecond;
  }
}

// The target of the frames drawn below full resolution (sRGB-encoded RGBA8, as the window's
// back buffer gets it, and depth), scaled up to the window with a linear filter.
class ScaledTarget {
 public:
  ScaledTarget() = default;
  ScaledTarget(const ScaledTarget&) = delete;
  ScaledTarget& operator=(const ScaledTarget&) = delete;
  ~ScaledTarget() { release(); }

  // Binds a width x height target for drawing, made (again) when the size changed.
  void bind(int width, int height) {
    if (width != width_ || height != height_) {
      release();
      glCreateFramebuffers(1, &fbo_);
      glCreateRenderbuffers(1, &color_);
      glCreateRenderbuffers(1, &depth_);
      glNamedRenderbufferStorage(color_, GL_RGBA8, width, height);
      glNamedRenderbufferStorage(depth_, GL_DEPTH_COMPONENT24, width, height);
      glNamedFramebufferRenderbuffer(fbo_, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
      glNamedFramebufferRenderbuffer(fbo_, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
      if (glCheckNamedFramebufferStatus(fbo_, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("demo: the scaled frame's framebuffer is incomplete");
      width_ = width;
      height_ = height;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  }
  // Copies what was drawn to the window's back buffer: 1:1 at the window's size, else scaled up.
  void present(int window_width, int window_height) const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    const bool same = width_ == window_width && height_ == window_height;
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, window_width, window_height, GL_COLOR_BUFFER_BIT,
                      same ? GL_NEAREST : GL_LINEAR);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  bool holds(int width, int height) const { return fbo_ != 0 && width == width_ && height == height_; }

 private:
  void release() {
    if (fbo_) glDeleteFramebuffers(1, &fbo_);
    if (color_) glDeleteRenderbuffers(1, &color_);
    if (depth_) glDeleteRenderbuffers(1, &depth_);
    fbo_ = color_ = depth_ = 0;
    width_ = height_ = 0;
  }
  GLuint fbo_ = 0, color_ = 0, depth_ = 0;
  int width_ = 0, height_ = 0;
};

// --ssaa N in the window: the mean of N x N offscreen renders (OwlRenderer::render, 4x MSAA),
// tone-mapped and encoded on the CPU as `criminowl render` writes them, copied into the bound
// framebuffer. N^2 times the draw: a still to look at, not an interactive rate.
void draw_supersampled(OwlRenderer& owl, const RenderParams& params, float frame, int w, int h) {
  GLint target = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
  const Image image = owl.render(params, frame, w, h, 4);
  const std::vector<float> display = display_encode(image);
  std::vector<float> rows(display.size());  // GL's rows, bottom up
  const size_t row = size_t(w) * 3;
  for (int y = 0; y < h; ++y) std::copy_n(&display[size_t(h - 1 - y) * row], row, &rows[size_t(y) * row]);
  GLuint texture = 0, fbo = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &texture);
  glTextureStorage2D(texture, 1, GL_RGBA8, w, h);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureSubImage2D(texture, 0, 0, 0, w, h, GL_RGB, GL_FLOAT, rows.data());
  glCreateFramebuffers(1, &fbo);
  glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, texture, 0);
  glBlitNamedFramebuffer(fbo, GLuint(target), 0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glDeleteFramebuffers(1, &fbo);
  glDeleteTextures(1, &texture);
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target));
}

// The owl into the window's back buffer at the rung's quality, through `target`: at full quality
// the window's size (copied 1:1, so the screenshot is what `criminowl render --msaa 1` draws, and
// the frame can be shown again without drawing it), else the rung's share of it, scaled up. Timed
// on the CPU and (one frame late) on the GPU.
void draw_owl(OwlRenderer& owl, DemoState& state, const QualityRung& rung, ScaledTarget& target, GpuTimer& gpu,
              int width, int height) {
  RenderParams params = state.params;
  if (rung.max_level > 0) params.max_level = std::min(params.max_level, rung.max_level);
  int w = width, h = height;
  if (!rung.full()) {
    w = std::max(1, int(std::lround(double(width) * rung.scale)));
    h = std::max(1, int(std::lround(double(height) * rung.scale)));
  }
  target.bind(w, h);
  glViewport(0, 0, w, h);
  glDisable(GL_FRAMEBUFFER_SRGB);  // draw() encodes sRGB itself
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const bool time_gpu = !gpu.pending();
  if (time_gpu) gpu.begin();
  const auto start = Clock::now();
  if (state.options.ssaa > 1)
    draw_supersampled(owl, params, state.frame, w, h);
  else
    owl.draw(params, state.frame, w, h, true);
  state.times.submit = ms_since(start);
  if (time_gpu) gpu.end();
  state.times.finish = owl.times().draw * 1e3;
  target.present(width, height);
  glViewport(0, 0, width, height);  // the panel draws over the whole window
}

// What makes a frame "moving" for the budget: the camera, the animation, any parameter.
struct MotionProbe {
  CameraParams camera;
  float frame = 0;
  std::string params;
  static MotionProbe of(const DemoState& state) {
    return {state.params.camera, state.frame, to_json(state.params).dump()};
  }
  bool differs(const MotionProbe& o) const {
    return camera.azimuth != o.camera.azimuth || camera.elevation != o.camera.elevation ||
           camera.distance != o.camera.distance || camera.fov != o.camera.fov || frame != o.frame || params != o.params;
  }
};

void write_screenshot(const DemoOptions& options, const DemoState& state, int width, int height, std::ostream& log) {
  if (width != options.width || height != options.height)
    log << "demo: warning: the window's framebuffer is " << width << " x " << height << ", not the requested "
        << options.width << " x " << options.height << '\n';
  save_screenshot(options.screenshot, width, height);
  log << "demo: wrote " << options.screenshot << " (" << width << " x " << height << ", frame " << state.frame << ")\n";
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Frames drawn and their wall time; the first compiles and warms up, so it is reported apart.
// With a budget, the moving and the still frames apart too, and how many still frames it took to
// reach full quality.
struct FrameCount {
  int drawn = 0;
  double first_ms = 0, rest_ms = 0;
  std::vector<double> moving_ms, still_ms, full_ms;
  int moving_full = 0;          // moving frames drawn at full quality (over budget, or none)
  int refine_frames = -1;       // still frames after the last moving one until full quality
  int still_since_moving = -1;  // still frames since the last moving one (-1: none moved yet)

  void add(double ms, bool moving, bool full) {
    (drawn == 0 ? first_ms : rest_ms) += ms;
    ++drawn;
    if (drawn == 1) return;  // compilation and warm-up
    (moving ? moving_ms : still_ms).push_back(ms);
    if (full) full_ms.push_back(ms);
    if (moving) {
      moving_full += full;
      still_since_moving = 0;
      refine_frames = -1;
    } else if (still_since_moving >= 0) {
      ++still_since_moving;
      if (full && refine_frames < 0) refine_frames = still_since_moving;
    }
  }
  void report(std::ostream& log, const FrameBudget& budget) const {
    log << "demo: " << drawn << " frames: the first " << first_ms << " ms";
    if (drawn > 1) log << ", then " << rest_ms / double(drawn - 1) << " ms per frame";
    log << '\n';
    if (!moving_ms.empty()) {
      log << "demo: moving: " << moving_ms.size() << " frames, median " << median(moving_ms) << " ms, max "
          << *std::max_element(moving_ms.begin(), moving_ms.end()) << " ms";
      if (budget.budget_ms() > 0) log << " (budget " << budget.budget_ms() << " ms)";
      log << '\n';
    }
    if (!still_ms.empty()) {
      log << "demo: still: " << still_ms.size() << " frames, median " << median(still_ms) << " ms";
      if (refine_frames > 0) log << "; full quality " << refine_frames << " frames after the motion stopped";
      if (!full_ms.empty()) log << "; a full-quality frame " << median(full_ms) << " ms (median)";
      log << '\n';
    }
  }
};

}  // namespace

std::string demo_data_dir() {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("CRIMINOWL_DATA_DIR"); env && *env) candidates.emplace_back(env);
  // Beside the GLSL library: an install's share/criminowl/{glsl,hdri}, or a checkout's glsl/ and
  // tests/data/hdri (the build tree's share/criminowl/glsl links to the checkout's glsl/).
  const fs::path glsl = default_glsl_directory();
  candidates.push_back(glsl.parent_path());
  candidates.push_back(glsl.parent_path() / "tests" / "data");
  std::error_code ec;
  for (const auto& dir : candidates)
    if (fs::is_directory(dir / "hdri", ec)) return fs::weakly_canonical(dir, ec).string();
  return {};
}

int run_demo(DemoOptions options, std::ostream& log) {
  const std::unique_ptr<GlContext> context = open_window(options, log);
  GLFWwindow* window = glfw_window(*context);
  const ShaderLibrary library;
  OwlRenderer owl(library);
  owl.set_mesh(std::move(options.mesh));
  DemoState state = initial_state(options, owl);

  const auto progress = [&log](const std::string& line) { log << "demo: " << line << '\n' << std::flush; };
  // The first prepare's errors (a bad --env) end the demo; later ones go back to what worked.
  owl.prepare(state.options, state.params, progress);
  state.scene = owl.describe_scene();
  state.needs_prepare = false;
  log << "demo: " << state.scene << '\n' << std::flush;

  Input input;
  input.ui = options.ui;
  install_callbacks(window, input);  // before ImGui, which chains them
  std::unique_ptr<ImGuiSession> imgui;
  if (options.ui) imgui = std::make_unique<ImGuiSession>(window);
  GpuTimer gpu;
  ScaledTarget scaled, full;  // the rungs below full quality; the last full-quality frame
  bool full_current = false;  // `full` holds this scene's frame: a still frame shows it again
  FrameBudget budget(options.budget_ms);
  // With --orbit-frames, the camera's steps a frame, as a left drag of 5 pixels would make them.
  constexpr float kOrbitDegreesPerFrame = 2.0f;

  double animation_time = state.frame / kOwlFramesPerSecond;
  auto last = Clock::now();
  FrameCount frames;
  MotionProbe before = MotionProbe::of(state);
  while (!glfwWindowShouldClose(window)) {
    glfwPollEvents();
    const auto now = Clock::now();
    const double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    if (frames.drawn > 0) state.times.frame = frames.drawn == 1 ? dt * 1e3 : 0.9 * state.times.frame + 0.1 * dt * 1e3;
    state.times.gpu = gpu.read(state.times.gpu);
    update(window, input, state, options.ui, dt, animation_time);
    const bool orbiting = frames.drawn < options.orbit_frames;
    if (orbiting)
      state.params.camera.azimuth = std::remainder(state.params.camera.azimuth + kOrbitDegreesPerFrame, 360.0f);
    // A slider being dragged would re-bake on every frame: wait for its release.
    const bool editing = options.ui && ImGui::IsAnyItemActive();
    if (state.needs_prepare && !editing) prepare_or_revert(owl, state, progress);
    const MotionProbe after = MotionProbe::of(state);
    const bool moving = orbiting || editing || after.differs(before);
    before = after;

    int width = 0, height = 0;
    glfwGetFramebufferSize(window, &width, &height);
    const bool final_frame = options.frames > 0 && frames.drawn + 1 >= options.frames;
    // The screenshot is what `criminowl render --msaa 1` draws: always at full quality.
    const QualityRung& rung = budget.next(moving, final_frame && !options.screenshot.empty());
    state.showing = budget.describe();
    if (moving) full_current = false;
    bool drew = false;
    if (width > 0 && height > 0) {
      if (rung.full() && full_current && full.holds(width, height)) {
        full.present(width, height);  // still: the same frame, not drawn again
        glViewport(0, 0, width, height);
      } else {
        drew = true;
        draw_owl(owl, state, rung, rung.full() ? full : scaled, gpu, width, height);
        full_current = rung.full();
      }
      if (final_frame && !options.screenshot.empty()) write_screenshot(options, state, width, height, log);
    }
    if (options.ui) {
      ImGui::Render();
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    }
    glfwSwapBuffers(window);
    const double frame_ms = ms_since(now);
    // The first frame compiles the programs: its time says nothing of the rung's cost; nor does a
    // frame shown again.
    if (frames.drawn > 0 && drew) budget.measured(frame_ms);
    if (options.orbit_frames > 0)
      log << "demo: frame " << frames.drawn << ": " << (moving ? "moving" : "still") << ", " << state.showing
          << (drew ? "" : " (shown again)") << ", " << frame_ms << " ms\n";
    frames.add(frame_ms, moving, rung.full() && drew);
    if (final_frame) break;
  }
  if (!options.screenshot.empty() && frames.drawn < options.frames)
    throw DemoError("demo: the window was closed after " + std::to_string(frames.drawn) + " of " +
                    std::to_string(options.frames) + " frames: no screenshot written");
  frames.report(log, budget);
  return 0;
}

}  // namespace criminowl::harness
