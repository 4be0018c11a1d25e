#include "runtime/ports.hpp"

#include <cstdlib>

#include <spdlog/spdlog.h>

#include "runtime/context.hpp"

namespace hibre::rt {

void unbound_port(const std::string& kind, const std::string& name) {
  spdlog::critical("{} '{}' used outside a running Module (no bus bound to it)", kind, name);
  std::abort();
}

void wrong_state_type(const std::string& module, const char* wanted) {
  spdlog::critical("module '{}': ctx.state<{}>() is not the type its spec declared", module, wanted);
  std::abort();
}

int64_t context_utime(const Context& ctx) { return ctx.now_utime(); }
const std::string& context_module(const Context& ctx) { return ctx.module(); }

}  // namespace hibre::rt
