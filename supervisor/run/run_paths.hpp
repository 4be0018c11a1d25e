#pragma once
// Where a run's files go: runs/<mission>-<YYYYmmdd-HHMMSS>/ under the
// project's root by default, made unique with -2, -3, ... when a run of the
// same mission started in the same second.
#include <ctime>
#include <functional>
#include <string>

namespace hibre::supervisor {

// root/runs/<mission>-<local time as YYYYmmdd-HHMMSS>
std::string default_out_dir(const std::string& root, const std::string& mission,
                            const std::tm& local_time);

// `dir` if nothing exists there, else dir-2, dir-3, ...
std::string unique_dir(const std::string& dir, const std::function<bool(const std::string&)>& exists);

}  // namespace hibre::supervisor
