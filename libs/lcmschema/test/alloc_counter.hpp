#pragma once
// Bytes handed out by operator new on this thread while a scope is open:
// what the guard tests measure of lcm-gen's decoder, whose danger is what it
// allocates. The test binary that links alloc_counter.cpp replaces the global
// operator new (and only that binary).
#include <cstddef>

namespace hibre::lcmschema::test {

class AllocationScope {
 public:
  AllocationScope();
  ~AllocationScope();
  AllocationScope(const AllocationScope&) = delete;
  AllocationScope& operator=(const AllocationScope&) = delete;
  size_t bytes() const;  // allocated since the scope opened
};

}  // namespace hibre::lcmschema::test
