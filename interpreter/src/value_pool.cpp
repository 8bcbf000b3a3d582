// The pool's slow paths (see pool.h): the address-space reservation blocks are cut from, and
// the hand-over of a thread's free lists when it ends.
#include <sys/mman.h>

#include <atomic>
#include <cstdint>
#include <mutex>

#include "pool.h"

namespace scad {
namespace pool {

namespace {

// Address space only: pages are backed when first touched. 8 GiB of values is far beyond what
// any OpenSCAD program we run builds; past it (or if the reservation fails) blocks come from
// ::operator new.
constexpr size_t kReserve = size_t(8) << 30;
constexpr size_t kHugePage = size_t(2) << 20;
// Small blocks are cut from per-thread chunks of this size.
constexpr size_t kChunk = 64 * 1024;

struct Region {
  uintptr_t end = 0;
  std::atomic<uintptr_t> next{0};
  Region() {
    void* p = mmap(nullptr, kReserve + kHugePage, PROT_READ | PROT_WRITE,
                   MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (p == MAP_FAILED) return;
    uintptr_t base = (reinterpret_cast<uintptr_t>(p) + kHugePage - 1) & ~(kHugePage - 1);
    // Advice only: without transparent huge pages the region works with 4 KiB pages.
    madvise(reinterpret_cast<void*>(base), kReserve, MADV_HUGEPAGE);
    next.store(base, std::memory_order_relaxed);
    end = base + kReserve;
  }
};

// Never unmapped: blocks may be freed until the process ends.
Region& region() {
  static Region r;
  return r;
}

/// `bytes` (a multiple of 16) of fresh memory, or nullptr when the region is used up.
void* carve(size_t bytes) {
  Region& r = region();
  if (r.end == 0) return nullptr;
  uintptr_t p = r.next.fetch_add(bytes, std::memory_order_relaxed);
  if (p > r.end || r.end - p < bytes) return nullptr;
  return reinterpret_cast<void*>(p);
}

void* fresh(size_t bytes) {
  void* p = carve(bytes);
  return p ? p : ::operator new(bytes);
}

/// Free lists of threads that ended, waiting for the next thread. Never destroyed: static
/// destructors may still free blocks.
struct Shared {
  std::mutex mutex;
  FreeLists free{};
};

Shared& shared() {
  static Shared* s = new Shared;
  return *s;
}

/// Appends every list of `src` to `dst` and empties `src`; `dst` takes src's chunk when it has
/// none (else the rest of src's chunk is dropped).
void moveLists(FreeLists& dst, FreeLists& src) {
  for (size_t c = 0; c < kClasses; ++c) {
    if (!src.heads[c]) continue;
    if (dst.heads[c])
      dst.tails[c]->next = src.heads[c];
    else
      dst.heads[c] = src.heads[c];
    dst.tails[c] = src.tails[c];
    src.heads[c] = nullptr;
  }
  if (dst.chunk == dst.chunkEnd) {
    dst.chunk = src.chunk;
    dst.chunkEnd = src.chunkEnd;
  }
  src.chunk = src.chunkEnd = nullptr;
}

/// A thread_local whose destructor runs at thread exit and hands the thread's lists over.
struct Handover {
  ~Handover() {
    ThreadLists& l = lists();
    Shared& s = shared();
    std::lock_guard<std::mutex> lock(s.mutex);
    moveLists(s.free, l.free);
    l.gone = true;
  }
};

}  // namespace

void registerThread(ThreadLists& l) {
  thread_local Handover handover;
  (void)handover;
  l.registered = true;
  Shared& s = shared();
  std::lock_guard<std::mutex> lock(s.mutex);
  moveLists(l.free, s.free);
}

void* refill(ThreadLists& l, size_t c) {
  if (!l.registered && !l.gone) {
    registerThread(l);
    if (void* b = l.free.pop(c)) return b;
  }
  size_t size = classSize(c);
  if (l.gone) {
    Shared& s = shared();
    {
      std::lock_guard<std::mutex> lock(s.mutex);
      if (void* b = s.free.pop(c)) return b;
    }
    return fresh(size);
  }
  if (c > kSmallClasses) return fresh(size);
  FreeLists& f = l.free;
  if (static_cast<size_t>(f.chunkEnd - f.chunk) < size) {
    char* p = static_cast<char*>(carve(kChunk));
    if (!p) return ::operator new(size);
    f.chunk = p;
    f.chunkEnd = p + kChunk;
  }
  void* b = f.chunk;
  f.chunk += size;
  return b;
}

void releaseShared(void* p, size_t c) {
  Shared& s = shared();
  std::lock_guard<std::mutex> lock(s.mutex);
  s.free.push(p, c);
}

}  // namespace pool
}  // namespace scad
