#include "camera/frame_latency.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <vector>

#include <hibre/features_t.hpp>
#include <hibre/goto_object_t.hpp>
#include <hibre/hw_encoders_t.hpp>
#include <hibre/image_t.hpp>
#include <hibre/servo_state_t.hpp>
#include <hibre/track_t.hpp>

#include "image_codec/image_codec.hpp"
#include "pipeline/pipeline.hpp"
#include "runtime/client.hpp"

namespace hibre::bench {

namespace {

constexpr int kWidth = 640, kHeight = 480;

// fig05's goal view: the 0.2 m square of dots 1 m ahead, centred.
const double kStarPx[4][2] = {{260, 180}, {380, 180}, {380, 300}, {260, 300}};

// The target as hibre-sim renders it: dark dots on a light plate, here 15 px
// right of and 10 px below the goal view, so that the servo has an error to
// act on in every frame (the robot does not move: the benchmark is its hardware).
std::vector<uint8_t> target_png() {
  std::vector<uint8_t> gray(static_cast<size_t>(kWidth * kHeight), 170);
  for (const auto& c : kStarPx) {
    const double cu = c[0] + 15, cv = c[1] + 10;
    for (int v = 0; v < kHeight; ++v)
      for (int u = 0; u < kWidth; ++u) {
        const double du = u + 0.5 - cu, dv = v + 0.5 - cv;
        if (du * du + dv * dv <= 11.0 * 11.0) gray[static_cast<size_t>(v * kWidth + u)] = 25;
      }
  }
  return image_codec::encode_png(gray.data(), kWidth, kHeight);
}

hibre::gain_schedule_t exponential(double beta, double gamma, double delta) {
  hibre::gain_schedule_t g{};
  g.kind = "exponential";
  g.beta = beta;
  g.gamma = gamma;
  g.delta = delta;
  return g;
}

hibre::goto_object_t goto_object() {
  hibre::goto_object_t g{};
  g.n_points = 4;
  for (const auto& c : kStarPx) g.s_star_px.push_back({c[0], c[1]});
  g.z_star = 1.0;
  g.depth = "desired";
  g.solver = "svd";
  g.gain_shape = "diagonal";
  g.gain_u = exponential(2.0, 10.0, 0.05);
  g.gain_v = exponential(0.5, 10.0, 0.1);
  g.tolerance_px = 2.0;
  g.timeout_s = 3600;
  return g;
}

// What the benchmark sees on the bus.
struct Chain {
  std::map<int64_t, Clock::time_point> published, features_at;  // by the frame's utime
  std::map<int64_t, Clock::time_point> command_of_frame;         // the first command that used it
  Clock::time_point last_command{};
  std::vector<Clock::time_point> motors;
  bool odometry = false;
  int commands = 0;
};

// Whether the request `id` has reached the status `want`; throws when it
// ended otherwise.
bool reached(rt::Client& client, int64_t id, rt::Reply::Status want, const char* what) {
  const auto r = client.latest(id);
  if (!r) return false;
  if (r->status == want) return true;
  if (r->final()) throw std::runtime_error(std::string("bench camera: ") + what + " ended: " + r->message);
  return false;
}

}  // namespace

void bench_frame_to_motor(Report& report, const FrameLatencyOptions& o) {
  char tmpl[] = "/tmp/hibre-bench-camera-XXXXXX";
  const char* dir = mkdtemp(tmpl);
  if (dir == nullptr) throw std::runtime_error("bench camera: cannot make a temporary folder");
  launcher::Launcher procs;
  procs.start(wall_module(o.bin_dir, "tracker", dir, o.verbose));
  procs.start(wall_module(o.bin_dir, "servo", dir, o.verbose));
  procs.start(wall_module(o.bin_dir, "base", dir, o.verbose));

  rt::Bus bus;
  rt::Client client(bus, "bench-camera");
  OneHop hop;
  Chain c;
  bus.subscribe("HIBRE/base/odometry", [&](const rt::Message&) { c.odometry = true; });
  bus.subscribe("HIBRE/tracker/features", [&](const rt::Message& m) {
    hibre::features_t f;
    if (f.decode(m.data, 0, static_cast<int>(m.size)) < 0) return;
    c.features_at.emplace(f.frame_utime, Clock::now());
  });
  bus.subscribe("HIBRE/servo/command", [&](const rt::Message&) {
    ++c.commands;
    c.last_command = Clock::now();
  });
  bus.subscribe("HIBRE/servo/servo", [&](const rt::Message& m) {
    hibre::servo_state_t s;
    if (s.decode(m.data, 0, static_cast<int>(m.size)) < 0 || s.state != "servoing") return;
    c.command_of_frame.emplace(s.frame_utime, c.last_command);  // its command came just before
  });
  bus.subscribe("HIBRE_HW/motors", [&](const rt::Message&) { c.motors.push_back(Clock::now()); });

  const std::vector<uint8_t> png = target_png();
  hibre::image_t frame{};
  frame.width = kWidth;
  frame.height = kHeight;
  frame.format = "png";
  frame.data = png;
  frame.size = static_cast<int32_t>(png.size());

  // The hardware's pace: encoders every 10 ms (a robot at rest), a frame every 100 ms.
  const int warmup = 10;
  int frames = 0;
  int64_t track_id = -1, goto_id = -1;
  bool tracking = false, servoing = false;
  const auto start = Clock::now();
  auto next_encoders = start, next_frame = start;
  while (true) {
    const auto now = Clock::now();
    if (us_between(start, now) > 90e6)
      throw std::runtime_error("bench camera: no command chain within 90 s (modules' logs in " + std::string(dir) +
                               "; odometry: " + (c.odometry ? "yes" : "none") + ", Track " +
                               (tracking ? "done" : "not done") + ", GotoObject " +
                               (servoing ? "accepted" : "not accepted") + ", " +
                               std::to_string(c.features_at.size()) + " features, " +
                               std::to_string(c.commands) + " commands, " + std::to_string(frames) + " frames)");
    if (now >= next_encoders) {
      hibre::hw_encoders_t e{};
      e.utime = wall_utime();
      bus.publish("HIBRE_HW/encoders", e);
      next_encoders += std::chrono::milliseconds(10);
    }
    if (now >= next_frame) {
      next_frame += std::chrono::milliseconds(100);
      frame.utime = wall_utime();
      if (servoing && c.commands > 0 && ++frames > warmup) c.published[frame.utime] = Clock::now();
      bus.publish("HIBRE_HW/camera", frame);
      hop.send(bus, static_cast<size_t>(frame.getEncodedSize()));
      if (frames >= warmup + o.frames) break;
    }
    if (c.odometry && track_id < 0) {
      hibre::track_t t{};
      t.n_dots = 4;
      t.timeout_s = 0;
      track_id = client.send("tracker", "Track", t);
    }
    if (track_id >= 0 && !tracking) tracking = reached(client, track_id, rt::Reply::Status::Done, "Track");
    if (tracking && goto_id < 0) goto_id = client.send("servo", "GotoObject", goto_object());
    if (goto_id >= 0 && !servoing) servoing = reached(client, goto_id, rt::Reply::Status::Accepted, "GotoObject");
    client.spin(1);
  }
  const auto end = Clock::now() + std::chrono::milliseconds(200);  // the last motors
  while (Clock::now() < end) client.spin(1);
  const std::vector<double> raw = hop.take();

  std::vector<double> to_motor, to_features, to_command, command_to_motor;
  for (const auto& [utime, sent] : c.published) {
    const auto cmd = c.command_of_frame.find(utime);
    if (cmd == c.command_of_frame.end()) continue;  // no command used it (a frame skipped)
    const auto m = std::upper_bound(c.motors.begin(), c.motors.end(), cmd->second);
    if (m == c.motors.end()) continue;
    to_motor.push_back(us_between(sent, *m));
    command_to_motor.push_back(us_between(cmd->second, *m));
    const auto f = c.features_at.find(utime);
    if (f == c.features_at.end()) continue;
    to_features.push_back(us_between(sent, f->second));
    to_command.push_back(us_between(f->second, cmd->second));
  }
  if (to_motor.empty())
    throw std::runtime_error("bench camera: no motor command used a measured frame (modules' logs in " +
                             std::string(dir) + ")");
  const std::string anchor = "raw LCM one hop";
  report.add({"frame to motor command, p50", median(to_motor), "us", median(raw), anchor,
              "(wall clock; tracker, servo, base as processes)"});
  report.add({"frame to motor command, p99", quantile(to_motor, 0.99), "us", quantile(raw, 0.99), anchor, ""});
  // Each hop is a step that its input triggered (framework/runtime: spec.trigger), not a period.
  report.add({"  frame to features (tracker), p50", median(to_features), "us", {}, "", "step on the frame"});
  report.add({"  features to servo command (servo), p50", median(to_command), "us", {}, "", "step on the features"});
  report.add({"  servo command to motors (base), p50", median(command_to_motor), "us", {}, "", "step on the command"});
  report.add({"frames measured (chained to a motor command)", static_cast<double>(to_motor.size()), "frames",
              {}, "", ""});
  report.add({"PNG frame size", static_cast<double>(png.size()), "bytes", {}, "", ""});
  procs.stop_all();
  std::filesystem::remove_all(dir);  // the modules' logs; kept when the chain failed (the errors above)
}

}  // namespace hibre::bench
