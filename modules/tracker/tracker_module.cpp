#include "tracker/tracker_module.hpp"

#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>

#include <hibre/empty_t.hpp>
#include <hibre/track_t.hpp>

#include "runtime/context.hpp"
#include "shared/camera_frame.hpp"
#include "image_codec/gray_view.hpp"
#include "runtime/logging.hpp"
#include "tracker/tracker.hpp"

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

namespace {

// What the codels share.
struct State {
  std::unique_ptr<TargetTracker> tracker;  // set while tracking (after Track, until Stop)
  CameraIntrinsics camera;
  int64_t frames = 0;           // since Track
  int64_t detections = 0;
  int64_t losses = 0;
  int64_t bad_frames = 0;       // since the module started
  hibre::features_t detection;  // the poster of the latest detection (Track's output)
  rt::LogLimiter refusals;      // a broken camera must not flood the log
  std::vector<uint8_t> pixels;  // a compressed frame, decoded (reused)
};
State& shared(rt::Context& ctx) { return ctx.state<State>(); }

// The handles of what make_spec() declares.
struct Ports {
  rt::Param<double> px, py, u0, v0;
  rt::Param<int64_t> threshold, min_dot_pixels, image_width, image_height;
  rt::Poster<hibre::features_t> features;
  rt::Input<hibre::image_t> image;
};
using IO = std::shared_ptr<const Ports>;

void publish(rt::Context& ctx, const Ports& io, hibre::features_t& m) {
  State& st = shared(ctx);
  m.frames = st.frames;
  m.detections = st.detections;
  m.losses = st.losses;
  m.bad_frames = st.bad_frames;
  io.features.publish(m);
}

void refuse_frame(rt::Context& ctx, const std::string& why) {
  State& st = shared(ctx);
  ++st.bad_frames;
  int64_t held = 0;
  if (st.refusals.allow(&held))
    spdlog::warn("frame refused ({} so far, {} not shown): {}", st.bad_frames, held, why);
}

// Every period: process the newest frame, if there is one.
void on_period(rt::Context& ctx, const Ports& io) {
  State& st = shared(ctx);
  const hibre::image_t* image = io.image.take_new();
  if (image == nullptr) return;
  if (!st.tracker) {
    hibre::features_t idle{};
    idle.frame_utime = image->utime;
    idle.state = "idle";
    idle.px = st.camera.px;
    idle.py = st.camera.py;
    idle.u0 = st.camera.u0;
    idle.v0 = st.camera.v0;
    publish(ctx, io, idle);
    return;
  }
  // Raw or PNG (image_t.format): read as every frame reader reads it.
  const shared::CameraFrame frame = shared::read_camera_frame(
      *image, static_cast<int>(io.image_width.get()), static_cast<int>(io.image_height.get()), st.pixels);
  if (!frame.problem.empty()) return refuse_frame(ctx, frame.problem);
  const GrayView& view = frame.view;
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
  publish(ctx, io, m);
  if (out.detected_this_frame) st.detection = m;
}

TrackerConfig config_from(const Ports& io, int threshold) {
  TrackerConfig c;
  c.camera = {io.px.get(), io.py.get(), io.u0.get(), io.v0.get()};
  c.detector.threshold = threshold;
  c.detector.min_dot_pixels = static_cast<int>(io.min_dot_pixels.get());
  return c;
}

class Track : public rt::Activity<hibre::track_t, hibre::features_t> {
 public:
  explicit Track(IO io) : io_(std::move(io)) {}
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
    const int threshold = input.threshold == 0    ? static_cast<int>(io_->threshold.get())
                          : input.threshold == -1 ? 0  // the core's "Otsu on each frame"
                                                  : input.threshold;
    const TrackerConfig config = config_from(*io_, threshold);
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
  IO io_;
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
  rt::ModuleSpec spec("tracker", "tracks the 4-dot target in the camera frames (paper, Section II)");
  spec.state(std::make_shared<State>()).period(0.02);
  const IO io = std::make_shared<const Ports>(Ports{
      spec.param<double>("px", 600.0, "focal length in pixels, x (normalized x = (u - u0) / px)", v::positive()),
      spec.param<double>("py", 600.0, "focal length in pixels, y", v::positive()),
      spec.param<double>("u0", 320.0, "principal point u (px)", v::in_range(0, 16384)),
      spec.param<double>("v0", 240.0, "principal point v (px)", v::in_range(0, 16384)),
      spec.param<int64_t>("threshold", 128,
                          "detection: gray level between the dots (darker) and the plate; 0 = Otsu on each frame",
                          v::in_range(0, 254)),
      spec.param<int64_t>("min_dot_pixels", 6, "detection: pixels a dot covers at least", v::in_range(1, 100000)),
      spec.param<int64_t>("image_width", 640, "frames of another width are refused (0: any)", v::in_range(0, 16384)),
      spec.param<int64_t>("image_height", 480, "frames of another height are refused (0: any)",
                          v::in_range(0, 16384)),
      spec.poster<hibre::features_t>("features",
                                     "the target's points in the last frame (pixels and normalized), validity, "
                                     "quality, status, centre of gravity, state, the frame's stamp; once per frame"),
      spec.input<hibre::image_t>("image", kDefaultCameraChannel, "camera frames (8-bit gray, raw or PNG)"),
  });
  spec.exception(kNotDetected, "Track: the target was not detected within the timeout");
  spec.activity<Track>("Track",
                       "track the target (track_t: n_dots, threshold, timeout_s); DONE with the features "
                       "of its first detection, tracking goes on until Stop",
                       [io] { return std::make_unique<Track>(io); })
      .raises({kNotDetected});
  spec.activity<Stop>("Stop", "stop tracking (features then say idle)").interrupts({"Track"});
  spec.every_period([io](rt::Context& ctx) { on_period(ctx, *io); });
  // On the wall clock a frame is tracked when it arrives, not at the next
  // 20 ms period (lockstep is unchanged: the step runs on its period's ticks).
  spec.trigger(io->image);
  return spec;
}

}  // namespace hibre::tracker
