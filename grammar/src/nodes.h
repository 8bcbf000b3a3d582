// Allocation of AST nodes. Every node is made with makeNode(), whose deleter never recurses:
// a 100,000-deep `[[[...]]]` or `a() b() c() ...` chain would otherwise be destroyed by a
// chain of nested destructors and overflow the native stack.
#pragma once

#include <memory>
#include <utility>

namespace scad::grammar {

/// Destroys `node` with `destroy`; if a destruction is already running on this thread the
/// node is queued instead, so the depth of nested destructor calls stays bounded.
void deferredDelete(void* node, void (*destroy)(void*));

template <class T>
struct DeferredDeleter {
  void operator()(T* p) const {
    deferredDelete(p, [](void* q) { delete static_cast<T*>(q); });
  }
};

template <class T, class... Args>
std::shared_ptr<T> makeNode(Args&&... args) {
  return std::shared_ptr<T>(new T(std::forward<Args>(args)...), DeferredDeleter<T>());
}

}  // namespace scad::grammar
