// Unit tests of the evaluator's allocator (interpreter/src/pool.h) and of the Value
// representation built on it: size classes, reuse, blocks freed on other threads and after a
// thread ended, and assignments whose source lives inside the value being replaced.
#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "pool.h"
#include "value.h"

namespace {

using scad::Value;
using scad::ValueList;
namespace pool = scad::pool;

TEST(ValuePool, ClassesCoverEverySize) {
  size_t previous = 0;
  for (size_t size = 1; size <= (size_t(1) << 20); size += size < 4096 ? 1 : size / 7) {
    size_t c = pool::classOf(size);
    ASSERT_LT(c, pool::kClasses) << size;
    EXPECT_GE(pool::classSize(c), size) << size;
    EXPECT_GE(c, previous) << size;  // classes grow with the size
    previous = c;
  }
  EXPECT_EQ(pool::classSize(pool::classOf(16)), 16u);
  EXPECT_EQ(pool::classSize(pool::classOf(513)), 1024u);
  EXPECT_EQ(pool::classSize(pool::classOf(pool::kMaxPooled)), pool::kMaxPooled);
}

TEST(ValuePool, FreedBlocksAreReused) {
  void* a = pool::allocate(48);
  pool::release(a, 48);
  void* b = pool::allocate(40);  // same class as 48
  EXPECT_EQ(a, b);
  pool::release(b, 40);
  void* big = pool::allocate(100000);
  pool::release(big, 100000);
  EXPECT_EQ(pool::allocate(70000), big);  // both in the 128 KiB class
  pool::release(big, 70000);
}

TEST(ValuePool, BlocksAreUsableMemory) {
  // Many live blocks of mixed sizes, written in full and checked: no two overlap.
  std::vector<std::pair<unsigned char*, size_t>> blocks;
  for (size_t i = 0; i < 20000; ++i) {
    size_t size = 1 + (i * 37) % 700;
    auto* p = static_cast<unsigned char*>(pool::allocate(size));
    for (size_t k = 0; k < size; ++k) p[k] = static_cast<unsigned char>(i);
    blocks.push_back({p, size});
  }
  for (size_t i = 0; i < blocks.size(); ++i) {
    for (size_t k = 0; k < blocks[i].second; ++k)
      ASSERT_EQ(blocks[i].first[k], static_cast<unsigned char>(i)) << i;
    pool::release(blocks[i].first, blocks[i].second);
  }
}

// The block a new thread gets for `size` (and frees again before it ends).
void* blockOnNewThread(size_t size) {
  void* block = nullptr;
  std::thread([&] {
    block = pool::allocate(size);
    pool::release(block, size);
  }).join();
  return block;
}

TEST(ValuePool, ListsOfAThreadThatEndedGoToTheNextThread) {
  // A size class nothing else in this test program uses.
  const size_t size = 3000;
  void* freed = blockOnNewThread(size);
  EXPECT_EQ(freed, blockOnNewThread(size));
}

// Frees its block in a thread_local destructor that runs after the pool's hand-over (it was
// constructed before the thread first used the pool).
struct LateFree {
  void* block = nullptr;
  size_t size = 0;
  ~LateFree() {
    if (block) pool::release(block, size);
  }
};

TEST(ValuePool, BlocksFreedAfterTheHandOverAreKept) {
  const size_t size = 5000;  // another class of its own
  void* late = nullptr;
  std::thread([&] {
    thread_local LateFree holder;
    holder.size = size;
    holder.block = pool::allocate(size);
    late = holder.block;
  }).join();
  EXPECT_EQ(late, blockOnNewThread(size));
}

TEST(ValuePool, ValuesMadeOnOneThreadDieOnAnother) {
  Value result;
  std::thread([&] {
    ValueList outer;
    for (int i = 0; i < 1000; ++i)
      outer.push_back(Value(ValueList{Value(i), Value(std::to_string(i)), Value(ValueList{})}));
    result = Value(std::move(outer));
  }).join();
  ASSERT_EQ(result.vec().size(), 1000u);
  EXPECT_EQ(result.vec()[999].vec()[1].str(), "999");
  double sum = 0;
  for (const Value& v : result.vec()) sum += v.vec()[0].toDouble();
  EXPECT_EQ(sum, 999.0 * 1000 / 2);
  result = Value();  // freed on this thread, after the maker ended
  EXPECT_TRUE(result.isUndef());
}

TEST(ValuePool, LargeListsGrowThroughTheClasses) {
  ValueList v;
  for (int i = 0; i < 1000000; ++i) v.push_back(Value(i % 1000));
  Value list(std::move(v));
  double sum = 0;
  for (const Value& x : list.vec()) sum += x.toDouble();
  EXPECT_EQ(sum, 1000.0 * 999 / 2 * 1000);
}

TEST(ValueRepresentation, IsSixteenBytes) { EXPECT_EQ(sizeof(Value), 16u); }

TEST(ValueRepresentation, AssignmentFromInsideTheReplacedValue) {
  // The only reference to the list is `v`; its element must survive the list's release.
  Value v(ValueList{Value(std::string("kept")), Value(2.0)});
  v = v.vec()[0];
  ASSERT_TRUE(v.isString());
  EXPECT_EQ(v.str(), "kept");
  Value w(ValueList{Value(ValueList{Value(7.0)})});
  Value inner = w.vec()[0];
  w = std::move(inner);
  ASSERT_TRUE(w.isVector());
  EXPECT_EQ(w.vec()[0].toDouble(), 7.0);
  Value self(std::string("same"));
  const Value& alias = self;
  self = alias;
  EXPECT_EQ(self.str(), "same");
  self = std::move(self);
  EXPECT_EQ(self.str(), "same");
}

TEST(ValueRepresentation, MovedFromValuesAreUndef) {
  Value s(std::string("text"));
  Value t(std::move(s));
  EXPECT_TRUE(s.isUndef());  // NOLINT(bugprone-use-after-move): documented state
  EXPECT_EQ(s.toDouble(), 0.0);
  EXPECT_EQ(t.str(), "text");
  Value n(3.5);
  Value m(std::move(n));
  EXPECT_EQ(m.toDouble(), 3.5);
}

}  // namespace
