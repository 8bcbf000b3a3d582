// The evaluator's allocator for value payloads, frames and list element buffers.
//
// Function calls make and drop a frame each, list operations a payload and an element buffer
// each; the general-purpose allocator's bookkeeping was a sixth of the run time of call-heavy
// programs, and fresh memory is expensive here in a second way: every first touch of a 4 KiB
// page is a page fault, about 10 us on the virtual machines we run on, so a program that builds
// 10 MB of lists spends 25 ms in the kernel. So:
//
// - Blocks come from one large address-space reservation (value_pool.cpp) marked for
//   transparent huge pages: memory is faulted in 2 MiB at a time. It is never returned to the
//   system; freed blocks are kept for reuse.
// - Sizes are rounded to classes: multiples of 16 bytes up to kMaxSmall, then powers of two up
//   to kMaxPooled. Larger requests go to ::operator new.
// - A freed block goes onto the free list of the thread that frees it (no locking). When a
//   thread ends, its lists are handed to the next thread that starts using the pool (the next
//   evaluation), under a mutex.
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>

namespace scad {
namespace pool {

constexpr size_t kGranule = 16;
constexpr size_t kMaxSmall = 512;
constexpr size_t kSmallClasses = kMaxSmall / kGranule;  // classes 1..kSmallClasses
constexpr int kMinLargeShift = 10;                      // 1 KiB
constexpr int kMaxLargeShift = 28;                      // 256 MiB
constexpr size_t kMaxPooled = size_t(1) << kMaxLargeShift;
constexpr size_t kClasses = kSmallClasses + 1 + (kMaxLargeShift - kMinLargeShift + 1);

struct FreeBlock {
  FreeBlock* next;
};

/// Free lists by class (tails are kept so that lists can be handed over in O(1)) and the rest
/// of a chunk, from which small blocks are cut when their list is empty.
struct FreeLists {
  FreeBlock* heads[kClasses];
  FreeBlock* tails[kClasses];
  char* chunk;
  char* chunkEnd;

  void push(void* p, size_t c) {
    FreeBlock* b = static_cast<FreeBlock*>(p);
    b->next = heads[c];
    if (!b->next) tails[c] = b;
    heads[c] = b;
  }
  void* pop(size_t c) {
    FreeBlock* b = heads[c];
    if (b) heads[c] = b->next;
    return b;
  }
};

/// One thread's lists. Trivially constructible: a thread_local of it needs no initialisation
/// guard.
struct ThreadLists {
  bool registered;  // the hand-over at thread exit is set up (value_pool.cpp)
  bool gone;        // the thread's lists were handed over: free straight to the shared lists
  FreeLists free;
};

inline ThreadLists& lists() {
  thread_local ThreadLists l;  // zero-initialised
  return l;
}

/// True once this thread's lists are gone (thread exit): blocks freed later, e.g. by static
/// destructors, go to the shared lists.
inline bool listsGone() { return lists().gone; }

inline size_t classOf(size_t size) {
  if (size <= kMaxSmall) return size <= kGranule ? 1 : (size + kGranule - 1) / kGranule;
  // Smallest power of two >= size, counted from 1 KiB.
  int shift = 64 - __builtin_clzll(static_cast<unsigned long long>(size - 1));
  return kSmallClasses + 1 + static_cast<size_t>(shift - kMinLargeShift);
}

inline size_t classSize(size_t c) {
  if (c <= kSmallClasses) return c * kGranule;
  return size_t(1) << (c - kSmallClasses - 1 + kMinLargeShift);
}

/// Slow paths (value_pool.cpp): a block of class `c` when its free list is empty; a free after
/// the thread's lists are gone; the first use of the pool on a thread.
void* refill(ThreadLists& l, size_t c);
void releaseShared(void* p, size_t c);
void registerThread(ThreadLists& l);

inline void* allocate(size_t size) {
  if (size > kMaxPooled) return ::operator new(size);
  size_t c = classOf(size);
  ThreadLists& l = lists();
  if (void* b = l.free.pop(c)) return b;
  return refill(l, c);
}

inline void release(void* p, size_t size) {
  if (size > kMaxPooled) {
    ::operator delete(p);
    return;
  }
  size_t c = classOf(size);
  ThreadLists& l = lists();
  if (__builtin_expect(!l.registered || l.gone, 0)) {
    if (l.gone) {
      releaseShared(p, c);
      return;
    }
    registerThread(l);
  }
  l.free.push(p, c);
}

/// A standard allocator over the pool, for std::__allocate_shared and the list buffers.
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
