#pragma once
// The fork/exec of one child, with everything that keeps it from outliving
// the launcher: its own process group (so a stop reaches its own children and
// Ctrl-C on the terminal does not), PR_SET_PDEATHSIG(SIGKILL), default signal
// dispositions and mask, no inherited file descriptors, stdin on /dev/null.
//
// Whether exec itself succeeded is known before spawn() returns: the child
// writes errno to a close-on-exec pipe when exec fails, and the parent reads
// until the pipe closes. So a failed start is a LaunchError with the path,
// never a process that exits with 127 later.
#include <sys/types.h>

#include <functional>
#include <string>

#include "launcher/process_spec.hpp"

namespace hibre::launcher {

// The executable argv[0] resolves to: checked as given when it has a '/',
// else searched in PATH (the spec's env PATH if it sets one). Throws
// LaunchError naming the process and the path when it does not exist, is not
// a regular file or is not executable.
std::string resolve_executable(const ProcessSpec& spec);

// Starts the child; returns its pid (which is also its process group id).
// `on_forked(pid)` runs in the parent right after fork, before exec is known
// to succeed, so that the orphan guard learns the group as early as possible.
// Throws LaunchError (after reaping the child) when the start failed.
pid_t spawn(const ProcessSpec& spec, const std::string& executable,
            const std::function<void(pid_t)>& on_forked);

}  // namespace hibre::launcher
