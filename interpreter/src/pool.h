// A per-thread free list for the evaluator's small, short-lived objects (frames, value
// payloads). Function calls make and drop a frame each, list operations a payload each; the
// general-purpose allocator's bookkeeping was a sixth of the run time of call-heavy programs.
//
// Blocks are grouped by size (multiples of 16 bytes up to kMaxPooled). A freed block goes onto
// the free list of the thread that frees it; each thread's blocks are released when it ends.
#pragma once

#include <cstddef>
#include <new>

namespace scad {
namespace pool {

constexpr size_t kGranule = 16;
constexpr size_t kMaxPooled = 512;
constexpr size_t kClasses = kMaxPooled / kGranule;

struct FreeBlock {
  FreeBlock* next;
};

struct ThreadLists {
  FreeBlock* heads[kClasses + 1] = {};
  ~ThreadLists() {
    for (FreeBlock*& head : heads)
      while (head) {
        FreeBlock* next = head->next;
        ::operator delete(static_cast<void*>(head));
        head = next;
      }
  }
};

inline ThreadLists& lists() {
  thread_local ThreadLists l;
  return l;
}

inline void* allocate(size_t size) {
  if (size > kMaxPooled) return ::operator new(size);
  size_t c = (size + kGranule - 1) / kGranule;
  FreeBlock*& head = lists().heads[c];
  if (FreeBlock* b = head) {
    head = b->next;
    return b;
  }
  return ::operator new(c* kGranule);
}

inline void release(void* p, size_t size) {
  if (size > kMaxPooled) {
    ::operator delete(p);
    return;
  }
  size_t c = (size + kGranule - 1) / kGranule;
  FreeBlock*& head = lists().heads[c];
  FreeBlock* b = static_cast<FreeBlock*>(p);
  b->next = head;
  head = b;
}

/// A standard allocator over the pool, for std::__allocate_shared.
template <typename T>
struct Allocator {
  using value_type = T;
  Allocator() = default;
  template <typename U>
  Allocator(const Allocator<U>&) {}
  T* allocate(size_t n) { return static_cast<T*>(pool::allocate(n * sizeof(T))); }
  void deallocate(T* p, size_t n) { pool::release(p, n * sizeof(T)); }
  template <typename U>
  bool operator==(const Allocator<U>&) const {
    return true;
  }
  template <typename U>
  bool operator!=(const Allocator<U>&) const {
    return false;
  }
};

}  // namespace pool
}  // namespace scad
