#include "alloc_counter.hpp"

#include <cstdlib>
#include <new>

namespace {
thread_local int t_open = 0;
thread_local size_t t_bytes = 0;

void* allocate(size_t n) {
  if (t_open > 0) t_bytes += n;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(size_t n) { return allocate(n); }
void* operator new[](size_t n) { return allocate(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, size_t) noexcept { std::free(p); }
void operator delete[](void* p, size_t) noexcept { std::free(p); }

namespace hibre::lcmschema::test {

AllocationScope::AllocationScope() {
  if (t_open++ == 0) t_bytes = 0;
}
AllocationScope::~AllocationScope() { --t_open; }
size_t AllocationScope::bytes() const { return t_bytes; }

}  // namespace hibre::lcmschema::test
