// Allocation of AST nodes. Every node is made with makeNode(): one allocation for the node and
// its reference count, and a destruction that never recurses. A 20,000-deep `[[[...]]]` or
// `a() b() c() ...` chain would otherwise be destroyed by a chain of nested destructors and
// could overflow the native stack (of a small thread, or at 100,000 levels).
//
// How: the allocator's destroy() first moves the node's children (shared pointers, so no
// reference count changes) to a per-thread list, then destroys the now shallow node; the
// outermost destroy() on the thread releases the list one entry at a time, and a child whose
// count drops to zero goes through the same destroy(), which only adds to the list.
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "grammar/grammar.h"

namespace scad::grammar {

/// The per-thread list of children waiting to be released.
struct PendingReleases {
  std::vector<std::shared_ptr<const void>> list;
  bool draining = false;
};
PendingReleases& pendingReleases();

inline void detach(ast::AssignmentList& args, PendingReleases& p) {
  for (auto& a : args) {
    if (a.expr) p.list.push_back(std::move(a.expr));
  }
}
template <class T>
void detach(std::vector<std::shared_ptr<T>>& v, PendingReleases& p) {
  for (auto& x : v) {
    if (x) p.list.push_back(std::move(x));
  }
}
inline void detachChildren(ast::Expr& e, PendingReleases& p) {
  detach(e.operands, p);
  detach(e.args, p);
  detach(e.args2, p);
}
inline void detachChildren(ast::Scope& s, PendingReleases& p) {
  detach(s.assignments, p);
  detach(s.functions, p);
  detach(s.modules, p);
  detach(s.children, p);
}
inline void detachChildren(ast::ModuleInstantiation& m, PendingReleases& p) {
  detach(m.args, p);
  if (m.scope) p.list.push_back(std::move(m.scope));
  if (m.elseScope) p.list.push_back(std::move(m.elseScope));
}
inline void detachChildren(ast::FunctionDefinition& f, PendingReleases& p) {
  detach(f.params, p);
  if (f.body) p.list.push_back(std::move(f.body));
}
inline void detachChildren(ast::ModuleDefinition& m, PendingReleases& p) {
  detach(m.params, p);
  if (m.body) p.list.push_back(std::move(m.body));
}

template <class T>
struct NodeAllocator {
  using value_type = T;
  NodeAllocator() = default;
  template <class U>
  NodeAllocator(const NodeAllocator<U>&) {}
  T* allocate(std::size_t n) { return std::allocator<T>().allocate(n); }
  void deallocate(T* p, std::size_t n) { std::allocator<T>().deallocate(p, n); }
  template <class U>
  void destroy(U* node) {
    PendingReleases& p = pendingReleases();
    detachChildren(*node, p);
    node->~U();
    if (p.draining) return;
    p.draining = true;
    while (!p.list.empty()) {
      std::shared_ptr<const void> next = std::move(p.list.back());
      p.list.pop_back();
      next.reset();  // may call destroy() again, which only appends to the list
    }
    p.draining = false;
  }
  template <class U>
  bool operator==(const NodeAllocator<U>&) const {
    return true;
  }
  template <class U>
  bool operator!=(const NodeAllocator<U>&) const {
    return false;
  }
};

template <class T>
std::shared_ptr<T> makeNode() {
  return std::allocate_shared<T>(NodeAllocator<T>());
}

}  // namespace scad::grammar
