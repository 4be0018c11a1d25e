#include "lines/lines_module.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <hibre/empty_t.hpp>
#include <hibre/image_t.hpp>
#include <hibre/track_line_t.hpp>

#include "lines/line_tracker.hpp"
#include "runtime/context.hpp"
#include "runtime/logging.hpp"
#include "runtime/one_step.hpp"
#include "image_codec/gray_view.hpp"
#include "shared/camera_frame.hpp"

namespace hibre::lines {

hibre::line_t to_message(const LineOutput& out, Side side, const Intrinsics& camera, int64_t frame_utime) {
  hibre::line_t m{};
  m.frame_utime = frame_utime;
  m.state = to_string(out.state);
  m.valid = out.valid;
  m.side = to_string(side);
  m.rho = out.line.rho;
  m.theta = out.line.theta;
  m.u1 = out.far.x();
  m.v1 = out.far.y();
  m.u2 = out.near.x();
  m.v2 = out.near.y();
  m.end_visible = out.end_visible;
  m.end_u = out.end_visible ? out.far.x() : 0;
  m.end_v = out.end_visible ? out.far.y() : 0;
  m.detected_this_frame = out.detected_this_frame;
  m.lost_this_frame = out.lost_this_frame;
  m.reason = out.reason;
  m.px = camera.px;
  m.py = camera.py;
  m.u0 = camera.u0;
  m.v0 = camera.v0;
  m.sites = out.sites;
  m.contrast = out.contrast;
  m.fit_rms_px = out.fit_rms_px;
  return m;
}

namespace {

// What the codels share.
struct State {
  std::unique_ptr<LineTracker> tracker;  // set from TrackLine until Stop
  int64_t frames = 0;                    // since TrackLine
  int64_t detections = 0;
  int64_t losses = 0;
  int64_t bad_frames = 0;                // since the module started
  hibre::line_t detection;               // the poster of the latest detection (TrackLine's output)
  rt::LogLimiter refusals;               // a broken camera must not flood the log
  std::vector<uint8_t> pixels;           // a compressed frame, decoded (reused)
};
State& shared(rt::Context& ctx) { return ctx.state<State>(); }

// The handles of what make_spec() declares.
struct Ports {
  rt::Param<double> px, py, u0, v0;
  rt::Param<int64_t> min_contrast, image_width, image_height, me_range;
  rt::Param<double> me_threshold;
  rt::Poster<hibre::line_t> line;
  rt::Input<hibre::image_t> image;
};
using IO = std::shared_ptr<const Ports>;

void publish(rt::Context& ctx, const Ports& io, hibre::line_t& m) {
  const State& st = shared(ctx);
  m.frames = st.frames;
  m.detections = st.detections;
  m.losses = st.losses;
  m.bad_frames = st.bad_frames;
  io.line.publish(m);
}

void refuse_frame(rt::Context& ctx, const std::string& why) {
  State& st = shared(ctx);
  ++st.bad_frames;
  int64_t held = 0;
  if (st.refusals.allow(&held)) spdlog::warn("frame refused ({} so far, {} not shown): {}", st.bad_frames, held, why);
}

Intrinsics camera_of(const Ports& io) { return {io.px.get(), io.py.get(), io.u0.get(), io.v0.get()}; }

// Every period: process the newest frame, if there is one.
void on_period(rt::Context& ctx, const Ports& io) {
  State& st = shared(ctx);
  const hibre::image_t* image = io.image.take_new();
  if (image == nullptr) return;
  if (!st.tracker) {
    hibre::line_t idle = to_message(LineOutput{}, Side::left, camera_of(io), image->utime);
    idle.state = "idle";
    idle.side = "";
    publish(ctx, io, idle);
    return;
  }
  // Raw or PNG (image_t.format): read as every frame reader reads it.
  const shared::CameraFrame frame = shared::read_camera_frame(
      *image, static_cast<int>(io.image_width.get()), static_cast<int>(io.image_height.get()), st.pixels);
  if (!frame.problem.empty()) return refuse_frame(ctx, frame.problem);
  const image_codec::GrayView& view = frame.view;
  LineOutput out;
  try {
    out = st.tracker->process(view, static_cast<double>(image->utime) * 1e-6);
  } catch (const std::invalid_argument& e) {
    return refuse_frame(ctx, e.what());  // e.g. a stamp that does not increase
  }
  ++st.frames;
  if (out.detected_this_frame) ++st.detections;
  if (out.lost_this_frame) ++st.losses;
  const LineConfig& c = st.tracker->config();
  hibre::line_t m = to_message(out, c.side, c.camera, image->utime);
  publish(ctx, io, m);
  if (out.detected_this_frame) st.detection = m;
}

class TrackLine : public rt::Activity<hibre::track_line_t, hibre::line_t> {
 public:
  explicit TrackLine(IO io) : io_(std::move(io)) {}
  rt::Outcome start(rt::Context& ctx) override {
    const std::optional<Side> side = parse_side(input.side);
    if (!side) return rt::Outcome::Error(kBadRequest, "side is \"" + input.side + "\", expected left or right");
    if (!std::isfinite(input.timeout_s) || input.timeout_s < 0)
      return rt::Outcome::Error(kBadRequest, "timeout_s must be finite and >= 0");
    if (input.min_contrast < 0 || input.min_contrast > 255)
      return rt::Outcome::Error(kBadRequest, "min_contrast is " + std::to_string(input.min_contrast) +
                                                 ", expected 0 (the parameter) or 1..255");
    LineConfig c;
    c.camera = camera_of(*io_);
    c.side = *side;
    c.probe.min_contrast = input.min_contrast > 0 ? input.min_contrast : static_cast<int>(io_->min_contrast.get());
    c.track.me_range = static_cast<int>(io_->me_range.get());
    c.track.me_threshold = io_->me_threshold.get();
    State& st = shared(ctx);
    try {
      st.tracker = std::make_unique<LineTracker>(c);
    } catch (const std::invalid_argument& e) {
      return rt::Outcome::Error(kBadRequest, e.what());
    }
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
      return rt::Step::Fail(kNotDetected, "no " + input.side + " wall/floor boundary detected in " +
                                              std::to_string(st.frames) + " frames within " +
                                              std::to_string(input.timeout_s) + " s");
    return rt::Step::Continue();
  }
  // Interrupted before a detection: tracking goes on (Stop is what ends it).
  std::string state() const override { return "detecting"; }

 private:
  IO io_;
  double started_s_ = 0;
};

}  // namespace

rt::ModuleSpec make_spec() {
  namespace v = rt::validators;
  rt::ModuleSpec spec("lines", "tracks the wall/floor boundary as a line feature (rho, theta) and sees the wall's end");
  spec.state(std::make_shared<State>()).period(0.02);
  const IO io = std::make_shared<const Ports>(Ports{
      spec.param<double>("px", 600.0, "focal length in pixels, x (normalized x = (u - u0) / px)", v::positive()),
      spec.param<double>("py", 600.0, "focal length in pixels, y", v::positive()),
      spec.param<double>("u0", 320.0, "principal point u (px)", v::in_range(0, 16384)),
      spec.param<double>("v0", 240.0, "principal point v (px); the horizon's row (horizontal optical axis)",
                         v::in_range(0, 16384)),
      spec.param<int64_t>("min_contrast", 30, "gray levels between wall and floor at least", v::in_range(1, 255)),
      spec.param<int64_t>("image_width", 640, "frames of another width are refused (0: any)", v::in_range(0, 16384)),
      spec.param<int64_t>("image_height", 480, "frames of another height are refused (0: any)", v::in_range(0, 16384)),
      spec.param<int64_t>("me_range", 20, "moving edges: search range along the normal (px)", v::in_range(1, 100)),
      spec.param<double>("me_threshold", 5000, "moving edges: likelihood threshold (vpMe)", v::positive()),
      spec.poster<hibre::line_t>("line",
                                 "the wall/floor boundary in the last frame: (rho, theta) normalized, its end points, "
                                 "end_visible with the wall's end, state; once per frame"),
      spec.input<hibre::image_t>("image", shared::kCameraChannel, "camera frames (8-bit gray, raw or PNG)"),
  });
  spec.exception(kNotDetected, "TrackLine: no boundary of the asked side within the timeout");
  spec.exception(kBadRequest, "TrackLine: a side other than left or right, or a bad timeout or contrast");
  spec.activity<TrackLine>("TrackLine",
                           "find the wall/floor boundary (track_line_t: side, timeout_s, min_contrast); DONE with "
                           "the line of its first detection, tracking goes on until Stop or the next TrackLine",
                           [io] { return std::make_unique<TrackLine>(io); })
      .raises({kNotDetected, kBadRequest});
  spec.activity<rt::OneStep>("Stop", "stop tracking (the line then says idle); interrupts TrackLine", [] {
        return std::make_unique<rt::OneStep>("stopping", [](rt::Context& ctx) { shared(ctx).tracker.reset(); });
      }).interrupts({"TrackLine"});
  spec.every_period([io](rt::Context& ctx) { on_period(ctx, *io); });
  // As the tracker: a frame is tracked when it arrives on the wall clock.
  spec.trigger(io->image);
  return spec;
}

}  // namespace hibre::lines
