#pragma once
// What the CLI's subcommands share: exit codes, the type registry, and a
// module's interface fetched over LCM.
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "runtime/client.hpp"
#include "hibre/lcmschema/registry.hpp"

namespace hibre::cli {

// Exit codes of `hibre call` (and the other subcommands where they fit).
enum Exit : int { kOk = 0, kFailed = 1, kUsage = 2, kError = 3, kTimeout = 4, kInterrupted = 5 };

// Every hibre type, parsed once.
const lcmschema::Registry& registry();

// A module's Interface reply (JSON), or nothing on timeout.
std::optional<nlohmann::json> fetch_interface(rt::Client& client, const std::string& module,
                                              double timeout_s);
// The entry of `service` in an interface, or null.
const nlohmann::json* find_service(const nlohmann::json& interface, const std::string& service);

// Where the build puts the executables (the directory of /proc/self/exe).
std::string bin_dir();

// Each subcommand adds itself to the app and returns the code to exit with
// through `result` when it ran.
void add_status(CLI::App& app, int& result);
void add_list(CLI::App& app, int& result);
void add_call(CLI::App& app, int& result);
void add_watch(CLI::App& app, int& result);
void add_publish(CLI::App& app, int& result);
void add_clock(CLI::App& app, int& result);
void add_bench(CLI::App& app, int& result);

}  // namespace hibre::cli
