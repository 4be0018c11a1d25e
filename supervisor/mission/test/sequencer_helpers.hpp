#pragma once
// Building missions in code (so that the evaluator's tests do not depend on
// the parser) and reading actions.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "mission/sequencer.hpp"

namespace hibre::mission::test {

inline TaskSpec task(const std::string& name, const std::string& module, double timeout_s,
                     PolicyTable policies = {}) {
  TaskSpec t;
  t.name = name;
  t.request.module = module;
  t.request.service = "Do_" + name;
  t.request.args = {{"task", name}};
  t.timeout_s = timeout_s;
  t.on_exception = std::move(policies);
  return t;
}

inline Mission mission(std::vector<TaskSpec> tasks, double timeout_s = 100,
                       PolicyTable policies = {}) {
  Mission m;
  m.name = "test";
  m.timeout_s = timeout_s;
  for (const char* name : {"base", "servo", "sim"}) {
    ModuleSpec s;
    s.name = name;
    s.binary = std::string("hibre-") + name;
    m.modules.push_back(s);
  }
  m.tasks = std::move(tasks);
  m.on_exception = std::move(policies);
  m.stop = Request{"base", "Stop", nlohmann::json::object()};
  return m;
}

inline ExceptionPolicy retry(int n, ExceptionPolicy::Action then = ExceptionPolicy::Action::abort) {
  return {ExceptionPolicy::Action::retry, n, then};
}
inline ExceptionPolicy skip() { return {ExceptionPolicy::Action::skip, 0, {}}; }
inline ExceptionPolicy abort_mission() { return {ExceptionPolicy::Action::abort, 0, {}}; }

inline PolicyTable table(std::map<std::string, ExceptionPolicy> by,
                         std::optional<ExceptionPolicy> fallback = std::nullopt) {
  return {std::move(by), fallback};
}

// The single SendRequest in `actions` (fails the test otherwise).
inline SendRequest sent(const std::vector<Action>& actions) {
  std::vector<SendRequest> s;
  for (const auto& a : actions)
    if (auto* r = std::get_if<SendRequest>(&a)) s.push_back(*r);
  EXPECT_EQ(s.size(), 1u) << "expected exactly one SendRequest";
  return s.empty() ? SendRequest{-1, "", 0, {}} : s[0];
}

// The actions' kinds, e.g. "abort send" or "stop finish".
inline std::string kinds(const std::vector<Action>& actions) {
  std::string out;
  for (const auto& a : actions) {
    if (!out.empty()) out += " ";
    out += std::visit(
        [](const auto& x) -> std::string {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, SendRequest>) return "send";
          if constexpr (std::is_same_v<T, AbortRequest>) return "abort";
          if constexpr (std::is_same_v<T, StopRobot>) return "stop";
          return "finish";
        },
        a);
  }
  return out;
}

inline Finish finished(const std::vector<Action>& actions) {
  EXPECT_FALSE(actions.empty());
  if (actions.empty()) return {};
  const auto* f = std::get_if<Finish>(&actions.back());
  EXPECT_NE(f, nullptr) << "the last action must be Finish";
  return f ? *f : Finish{};
}

}  // namespace hibre::mission::test
