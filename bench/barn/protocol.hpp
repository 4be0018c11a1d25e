#pragma once
// The BARN protocol (../shared/bench/barn/README.md; a copy of the data is in
// sim/worlds/barn): start, goal, success radius, timeout, the evaluation
// worlds and each world's reference path length L (barn_meta.json), the
// outcome of a trial, and its score.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace hibre::barn {

struct Protocol {
  Eigen::Vector2d start{-2.25, 3.0};
  double start_heading = 1.57;
  Eigen::Vector2d goal{-2.25, 13.0};
  double success_radius = 1.0;  // m, the robot's centre to the goal
  double timeout = 100.0;       // s of simulated time
  std::vector<int> eval_worlds;  // 0, 6, ..., 294
  std::vector<double> path_length;  // L of world i (run.py's), empty without meta
};

// The protocol's values as barn_meta.json gives them; errors are
// strict_yaml::Error naming the file (and the key).
Protocol load_protocol(const std::string& meta_path);

enum class Outcome { success, collision, timeout };
const char* outcome_name(Outcome o);

// Success when the centre is within the radius, a collision on any contact,
// a timeout at the time limit; nothing yet otherwise. Collision wins: a robot
// that touches an obstacle on the goal's circle has failed.
struct TrialState {
  double time = 0;
  Eigen::Vector2d position{0, 0};
  bool collided = false;
};
bool decided(const Protocol& p, const TrialState& s, Outcome* outcome);

// BARN's score of one trial: success * opt_t / clip(t, 2 opt_t, 8 opt_t),
// opt_t = L / 2 m/s (so at most 0.5). lower_clip = 4 gives the 2022-2024 rule.
double score(bool success, double time, double path_length, double lower_clip = 2.0);

}  // namespace hibre::barn
