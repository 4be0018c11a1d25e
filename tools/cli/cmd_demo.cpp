// hibre demo (temporary, until the supervisor's demo mission exists): starts
// the runtime's example module as a process in a private network namespace
// and drives it through a request, an activity and an interrupt.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include <hibre/example_move_t.hpp>
#include <hibre/example_state_t.hpp>
#include <hibre/example_wait_t.hpp>

#include "cli_common.hpp"

namespace hibre::cli {

namespace {

int run_demo() {
  if (!std::getenv("HIBRE_IN_NETNS")) {
    const std::string netns = std::string(HIBRE_SOURCE_DIR) + "/tools/netns-run";
    const std::string self = bin_dir() + "/hibre-cli";
    ::execl(netns.c_str(), netns.c_str(), self.c_str(), "demo", static_cast<char*>(nullptr));
    std::perror("hibre demo: exec netns-run");
    return kFailed;
  }
  std::printf("hibre demo (temporary): the runtime's example module, driven over LCM.\n"
              "The mission demo (Fig. 14) replaces it when the supervisor lands.\n\n");
  const std::string exe = bin_dir() + "/hibre-example";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl(exe.c_str(), exe.c_str(), static_cast<char*>(nullptr));
    std::perror("hibre demo: exec hibre-example");
    ::_exit(127);
  }
  rt::Bus bus;
  rt::Client client(bus, "demo");
  int rc = kOk;
  auto iface = fetch_interface(client, "example", 5.0);
  if (!iface) {
    std::fprintf(stderr, "hibre demo: the example module did not answer\n");
    rc = kFailed;
  } else {
    std::printf("module 'example' is up (pid %d): %zu services, %zu posters\n", pid,
                (*iface)["services"].size(), (*iface)["posters"].size());
    hibre::example_state_t last{};
    bus.subscribe("HIBRE/example/state", [&](const rt::Message& m) { rt::decode(m.data, m.size, last); });
    hibre::example_wait_t w{};
    w.duration_s = 30;
    const int64_t wait_id = client.send("example", "Wait", w);
    hibre::example_move_t mv{};
    mv.target = 1.0;
    mv.speed = 0.5;
    std::printf("Wait(30 s) started; MoveTo(target 1.0 m, 0.5 m/s) interrupts it:\n");
    const int64_t start = rt::wall_utime();
    rt::Reply r = client.call("example", "MoveTo", rt::encode(mv), 10.0, [&](const rt::Reply&) {
      std::printf("  MoveTo ACCEPTED\n");
    });
    (void)start;
    std::printf("  position %.3f m (poster #%ld)\n", last.position,
                static_cast<long>(last.header.sequence));
    std::printf("  MoveTo: %s after %.2f s\n", rt::to_string(r.status),
                static_cast<double>(rt::wall_utime() - start) * 1e-6);
    auto wr = client.latest(wait_id);
    std::printf("  Wait: %s (%s)\n", wr ? rt::to_string(wr->status) : "no reply",
                wr ? wr->message.c_str() : "");
    if (r.status != rt::Reply::Status::Done) rc = kFailed;
  }
  ::kill(pid, SIGTERM);
  int st = 0;
  ::waitpid(pid, &st, 0);
  std::printf("\nexample module stopped (%s). Try: ./hibre test, ./hibre bench runtime\n",
              WIFEXITED(st) && WEXITSTATUS(st) == 0 ? "clean exit" : "abnormal exit");
  return rc;
}

}  // namespace

void add_demo(CLI::App& app, int& result) {
  auto* sub = app.add_subcommand("demo", "the temporary demo: the runtime's example module");
  sub->callback([&result] { result = run_demo(); });
}

}  // namespace hibre::cli
