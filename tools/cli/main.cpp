// hibre-cli: the subcommands of ./hibre that talk to running modules.
#include <cstdio>

#include "cli/cli_common.hpp"

int main(int argc, char** argv) {
  CLI::App app{"hibre: GenoM-style modules over LCM", "hibre"};
  app.require_subcommand(1);
  int result = hibre::cli::kOk;
  hibre::cli::add_status(app, result);
  hibre::cli::add_list(app, result);
  hibre::cli::add_call(app, result);
  hibre::cli::add_watch(app, result);
  hibre::cli::add_publish(app, result);
  hibre::cli::add_clock(app, result);
  hibre::cli::add_bench(app, result);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : hibre::cli::kUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hibre: %s\n", e.what());
    return hibre::cli::kFailed;
  }
  return result;
}
