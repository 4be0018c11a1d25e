#pragma once
// What the guard tests need of lcm-gen's own C++: its decoder run on bytes,
// for every type lcm-gen generated (hibre's lcmtypes and the test types),
// with what it threw, returned and allocated, or in a child process for
// bytes it may not survive.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "wire_edit.hpp"
#include "type_table.hpp"

namespace hibre::lcmschema::test {

struct CppDecode {
  bool threw = false;
  int returned = -1;     // lcm-gen's decode(): bytes read, or < 0
  size_t allocated = 0;  // bytes operator new handed out during it
  bool whole(size_t size) const { return !threw && returned == static_cast<int>(size); }
};

template <class T>
CppDecode cpp_decode(const Bytes& bytes) {
  CppDecode r;
  T msg{};
  AllocationScope scope;
  try {
    r.returned = msg.decode(bytes.data(), 0, static_cast<int>(bytes.size()));
  } catch (const std::exception&) {
    r.threw = true;
  }
  r.allocated = scope.bytes();
  return r;
}

// What lcm-gen's decoder does with bytes the guard refused, run in a child
// process with 512 MB of address space: it may read past the buffer or ask for
// gigabytes, which is why the guard refuses them.
enum class Isolated { Whole, Partial, Threw, Crashed };

template <class T>
Isolated cpp_decode_isolated(const Bytes& bytes) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const rlimit limit{size_t{512} << 20, size_t{512} << 20};
    ::setrlimit(RLIMIT_AS, &limit);
    T msg{};
    try {
      const int n = msg.decode(bytes.data(), 0, static_cast<int>(bytes.size()));
      ::_exit(n == static_cast<int>(bytes.size()) ? 0 : 1);
    } catch (...) {
      ::_exit(2);
    }
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status)) return Isolated::Crashed;
  return WEXITSTATUS(status) == 0 ? Isolated::Whole
         : WEXITSTATUS(status) == 1 ? Isolated::Partial
                                    : Isolated::Threw;
}

struct TypeCase {
  const char* name;  // the LCM name, "hibre.request_t"
  CppDecode (*decode)(const Bytes&);
  Isolated (*decode_isolated)(const Bytes&);
};

// Every generated type (the list comes from lcm-gen's output, not our parser).
inline const std::vector<TypeCase>& type_cases() {
#define HIBRE_GUARD_TYPE_CASE(cpp, lcm) TypeCase{lcm, &cpp_decode<cpp>, &cpp_decode_isolated<cpp>},
  static const std::vector<TypeCase> cases = {HIBRE_SCHEMA_TEST_TYPES(HIBRE_GUARD_TYPE_CASE)};
#undef HIBRE_GUARD_TYPE_CASE
  return cases;
}

// What lcm-gen may allocate for a message the guard accepted: a vector or a
// string per few bytes at most, plus the elements that take no bytes (empty
// rows, empty structs: at most 65536, each a vector at most).
inline size_t allocation_bound(size_t size) { return 64 * size + 32 * (size_t{1} << 16) + 4096; }

}  // namespace hibre::lcmschema::test
