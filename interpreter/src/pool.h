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

/// Set once this thread's lists are gone (thread exit): blocks freed later, e.g. by static
/// destructors, go straight back to the general allocator. (A trivial thread_local: it stays
/// readable after the thread's other thread_locals are destroyed.)
inline bool& listsGone() {
  thread_local bool gone = false;
  return gone;
}

struct ThreadLists {
  FreeBlock* heads[kClasses + 1] = {};
  ~ThreadLists() {
    listsGone() = true;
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
  if (size > kMaxPooled || listsGone()) return ::operator new(size);
  size_t c = (size + kGranule - 1) / kGranule;
  FreeBlock*& head = lists().heads[c];
  if (FreeBlock* b = head) {
    head = b->next;
    return b;
  }
  return ::operator new(c* kGranule);
}

inline void release(void* p, size_t size) {
  if (size > kMaxPooled || listsGone()) {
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
