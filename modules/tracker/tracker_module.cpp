#include "tracker_module.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>

#include <hibre/empty_t.hpp>
#include <hibre/track_t.hpp>

#include "context.hpp"
#include "gray_view.hpp"
#include "tracker.hpp"

namespace hibre::tracker {

hibre::features_t to_message(const TrackerOutput& out, const CameraIntrinsics& camera,
                             int64_t frame_utime) {
  hibre::features_t m{};
  m.frame_utime = frame_utime;
  m.state = to_string(out.state);
  m.valid = out.state == TrackerState::tracking && out.cog_valid;
  m.n_points = static_cast<int16_t>(out.points.size());
  m.points.resize(out.points.size());
  for (size_t i = 0; i < out.points.size(); ++i) {
    const TrackedPoint& p = out.points[i];
    hibre::feature_point_t& q = m.points[i];
    q.u = p.pixel.x();
    q.v = p.pixel.y();
    q.x = p.normalized.x();
    q.y = p.normalized.y();
    q.valid = p.valid;
    q.quality = p.quality;
    q.status = to_string(p.status);
    q.pixel_count = p.pixel_count;
  }
  m.cog_u = out.cog_pixel.x();
  m.cog_v = out.cog_pixel.y();
  m.cog_x = out.cog_normalized.x();
  m.cog_y = out.cog_normalized.y();
  m.cog_valid = out.cog_valid;
  m.detected_this_frame = out.detected_this_frame;
  m.lost_this_frame = out.lost_this_frame;
  m.reason = out.reason;
  m.px = camera.px;
  m.py = camera.py;
  m.u0 = camera.u0;
  m.v0 = camera.v0;
  return m;
}

std::string frame_problem(const hibre::image_t& image, int expected_width, int expected_height) {
  const std::string dims = std::to_string(image.width) + "x" + std::to_string(image.height);
  if (image.width <= 0 || image.height <= 0 || image.width > 16384 || image.height > 16384)
    return "frame dimensions " + dims + " are not usable";
  const int64_t pixels = static_cast<int64_t>(image.width) * image.height;
  if (image.size != pixels || static_cast<int64_t>(image.data.size()) != pixels)
    return "frame " + dims + " carries " + std::to_string(image.size) + " bytes, not width * height = " +
           std::to_string(pixels);
  if ((expected_width > 0 && image.width != expected_width) ||
      (expected_height > 0 && image.height != expected_height))
    return "frame is " + dims + ", expected " + std::to_string(expected_width) + "x" +
           std::to_string(expected_height) + " (parameters image_width, image_height)";
  return "";
}

namespace {

// What the codels share.
struct State {
  std::unique_ptr<TargetTracker> tracker;  // set while tracking (after Track, until Stop)
  CameraIntrinsics camera;
  int64_t images_seen = 0;      // count of the image input already handled
  int64_t frames = 0;           // since Track
  int64_t detections = 0;
  int64_t losses = 0;
  int64_t bad_frames = 0;       // since the module started
  hibre::features_t detection;  // the poster of the latest detection (Track's output)
};
State& shared(rt::Context& ctx) { return ctx.state<State>(); }

void publish(rt::Context& ctx, hibre::features_t& m) {
  State& st = shared(ctx);
  m.frames = st.frames;
  m.detections = st.detections;
  m.losses = st.losses;
  m.bad_frames = st.bad_frames;
  ctx.publish("features", m);
}

void refuse_frame(rt::Context& ctx, const std::string& why) {
  State& st = shared(ctx);
  ++st.bad_frames;
  // A few messages, then one in a hundred: a broken camera must not flood the log.
  if (st.bad_frames <= 5 || st.bad_frames % 100 == 0)
    std::fprintf(stderr, "%s: frame refused (%lld so far): %s\n", ctx.module().c_str(),
                 static_cast<long long>(st.bad_frames), why.c_str());
}

// Every period: process the newest frame, if there is one.
void on_period(rt::Context& ctx) {
  State& st = shared(ctx);
  const rt::Context::InputSlot* slot = ctx.input_slot("image");
  if (slot == nullptr || slot->count == st.images_seen) return;
  st.images_seen = slot->count;
  const auto* image = ctx.input<hibre::image_t>("image");
  if (!st.tracker) {
    hibre::features_t idle{};
    idle.frame_utime = image->utime;
    idle.state = "idle";
    idle.px = st.camera.px;
    idle.py = st.camera.py;
    idle.u0 = st.camera.u0;
    idle.v0 = st.camera.v0;
    publish(ctx, idle);
    return;
  }
  const std::string problem =
      frame_problem(*image, static_cast<int>(ctx.params().integer("image_width")),
                    static_cast<int>(ctx.params().integer("image_height")));
  if (!problem.empty()) return refuse_frame(ctx, problem);
  const GrayView view(image->data.data(), image->width, image->height);
  TrackerOutput out;
  try {
    out = st.tracker->process(view, static_cast<double>(image->utime) * 1e-6);
  } catch (const std::invalid_argument& e) {
    return refuse_frame(ctx, e.what());  // e.g. a stamp that does not increase
  }
  ++st.frames;
  if (out.detected_this_frame) ++st.detections;
  if (out.lost_this_frame) ++st.losses;
  hibre::features_t m = to_message(out, st.camera, image->utime);
  publish(ctx, m);
  if (out.detected_this_frame) st.detection = m;
}

TrackerConfig config_from(const rt::Parameters& p, int threshold) {
  TrackerConfig c;
  c.camera = {p.number("px"), p.number("py"), p.number("u0"), p.number("v0")};
  c.detector.threshold = threshold;
  c.detector.min_dot_pixels = static_cast<int>(p.integer("min_dot_pixels"));
  return c;
}

class Track : public rt::Activity<hibre::track_t, hibre::features_t> {
 public:
  rt::Outcome start(rt::Context& ctx) override {
    if (input.n_dots != 4)
      return rt::Outcome::Error(rt::exc::kInvalidArgument,
                                "n_dots is " + std::to_string(input.n_dots) +
                                    ": the tracker knows 4-dot targets only");
    if (input.threshold < -1 || input.threshold > 254)
      return rt::Outcome::Error(rt::exc::kInvalidArgument,
                                "threshold is " + std::to_string(input.threshold) +
                                    ", expected -1 (Otsu), 0 (the parameter) or 1..254");
    if (!std::isfinite(input.timeout_s) || input.timeout_s < 0)
      return rt::Outcome::Error(rt::exc::kInvalidArgument, "timeout_s must be finite and >= 0");
    const int threshold = input.threshold == 0    ? static_cast<int>(ctx.params().integer("threshold"))
                          : input.threshold == -1 ? 0  // the core's "Otsu on each frame"
                                                  : input.threshold;
    const TrackerConfig config = config_from(ctx.params(), threshold);
    State& st = shared(ctx);
    try {
      st.tracker = std::make_unique<TargetTracker>(config);
    } catch (const std::invalid_argument& e) {
      return rt::Outcome::Error(rt::exc::kInvalidArgument, e.what());
    }
    st.camera = config.camera;
    st.frames = st.detections = st.losses = 0;
    started_s_ = ctx.now_s();
    return rt::Outcome::Ok();
  }
  rt::Step step(rt::Context& ctx) override {
    State& st = shared(ctx);
    if (st.detections > 0) {
      output = st.detection;
      return rt::Step::Done();
    }
    if (input.timeout_s > 0 && ctx.now_s() - started_s_ >= input.timeout_s)
      return rt::Step::Fail(kNotDetected, "no 4-dot target detected in " + std::to_string(st.frames) +
                                              " frames within " + std::to_string(input.timeout_s) +
                                              " s");
    return rt::Step::Continue();
  }
  // Interrupted before a detection: tracking goes on (Stop is what ends it).
  std::string state() const override { return "detecting"; }

 private:
  double started_s_ = 0;
};

class Stop : public rt::Activity<hibre::empty_t, hibre::empty_t> {
 public:
  rt::Outcome start(rt::Context& ctx) override {
    shared(ctx).tracker.reset();
    return rt::Outcome::Ok();
  }
  rt::Step step(rt::Context&) override { return rt::Step::Done(); }
  std::string state() const override { return "stopping"; }
};

}  // namespace

rt::ModuleSpec make_spec() {
  namespace v = rt::validators;
  using rt::ParamType;
  auto st = std::make_shared<State>();
  rt::ModuleSpec spec("tracker", "tracks the 4-dot target in the camera frames (paper, Section II)");
  spec.state(st);
  spec.period(0.02)
      .parameter("px", ParamType::Number, 600.0, "focal length in pixels, x (normalized x = (u - u0) / px)",
                 v::positive())
      .parameter("py", ParamType::Number, 600.0, "focal length in pixels, y", v::positive())
      .parameter("u0", ParamType::Number, 320.0, "principal point u (px)", v::in_range(0, 16384))
      .parameter("v0", ParamType::Number, 240.0, "principal point v (px)", v::in_range(0, 16384))
      .parameter("threshold", ParamType::Integer, 128,
                 "detection: gray level between the dots (darker) and the plate; 0 = Otsu on each frame",
                 v::in_range(0, 254))
      .parameter("min_dot_pixels", ParamType::Integer, 6, "detection: pixels a dot covers at least",
                 v::in_range(1, 100000))
      .parameter("image_width", ParamType::Integer, 640, "frames of another width are refused (0: any)",
                 v::in_range(0, 16384))
      .parameter("image_height", ParamType::Integer, 480, "frames of another height are refused (0: any)",
                 v::in_range(0, 16384))
      .exception(kNotDetected, "Track: the target was not detected within the timeout")
      .poster<hibre::features_t>("features",
                                 "the target's points in the last frame (pixels and normalized), validity, "
                                 "quality, status, centre of gravity, state, the frame's stamp; once per frame")
      .input<hibre::image_t>("image", kDefaultCameraChannel, "camera frames (8-bit gray)");
  spec.activity<Track>("Track",
                       "track the target (track_t: n_dots, threshold, timeout_s); DONE with the features "
                       "of its first detection, tracking goes on until Stop")
      .raises({kNotDetected});
  spec.activity<Stop>("Stop", "stop tracking (features then say idle)").interrupts({"Track"});
  spec.every_period(on_period);
  return spec;
}

}  // namespace hibre::tracker
