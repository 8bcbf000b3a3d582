// The evaluator's environments. A Context is one lexical frame: the variables bound in it
// (parameters, scope assignments, let/for bindings, `$` variables set there) and the function
// and module definitions of the scope it evaluates. Ordinary names resolve through `parent`
// (lexical); `$` names resolve through the evaluator's stack of active contexts (dynamic), as
// OpenSCAD 2021.01 does.
//
// Names are interned to small integers (Sym) once per AST node, so a lookup is a scan of a
// few ints in a flat vector; frames are heap objects only because closures may keep them.
// Frames are counted with LocalPtr (plain, not atomic, reference counts; see value.h).
#pragma once

#include <cstddef>
#include <memory>
#include <new>
#include <string>
#include <unordered_map>
#include <vector>

#include "grammar/grammar.h"
#include "value.h"

namespace scad {

using Sym = int;

/// Function and module definitions of one ast::Scope, by interned name (last one wins), and
/// the scope's assignments hoisted: one entry per name at its first position, holding the
/// expression of its last assignment.
struct ScopeTable {
  struct Hoisted {
    Sym sym;
    bool dollar;
    const ast::Assignment* assignment;
  };
  std::unordered_map<Sym, const ast::FunctionDefinition*> functions;
  std::unordered_map<Sym, const ast::ModuleDefinition*> modules;
  std::vector<Hoisted> assignments;
  bool hasDollarAssignment = false;
};

struct Binding {
  Sym sym;
  Value value;
};

/// The bindings of one frame: a vector with room for a few bindings inside the frame itself,
/// so the usual call (up to kInline parameters) allocates the frame and nothing else.
class BindingList {
 public:
  static constexpr size_t kInline = 4;
  BindingList() = default;
  BindingList(const BindingList& o) { append(o); }
  BindingList& operator=(const BindingList& o) {
    if (this != &o) {
      clear();
      append(o);
    }
    return *this;
  }
  ~BindingList() {
    clear();
    if (data_ != local()) ::operator delete(data_);
  }

  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  Binding* begin() { return data_; }
  Binding* end() { return data_ + size_; }
  const Binding* begin() const { return data_; }
  const Binding* end() const { return data_ + size_; }
  Binding& operator[](size_t i) { return data_[i]; }
  const Binding& operator[](size_t i) const { return data_[i]; }

  void reserve(size_t n) {
    if (n <= capacity_) return;
    Binding* fresh = static_cast<Binding*>(::operator new(n * sizeof(Binding)));
    for (size_t i = 0; i < size_; ++i) {
      new (fresh + i) Binding(std::move(data_[i]));
      data_[i].~Binding();
    }
    if (data_ != local()) ::operator delete(data_);
    data_ = fresh;
    capacity_ = n;
  }
  void push_back(Binding b) {
    if (size_ == capacity_) reserve(capacity_ * 2);
    new (data_ + size_) Binding(std::move(b));
    ++size_;
  }
  void clear() {
    for (size_t i = 0; i < size_; ++i) data_[i].~Binding();
    size_ = 0;
  }

 private:
  Binding* local() { return reinterpret_cast<Binding*>(storage_); }
  void append(const BindingList& o) {
    reserve(size_ + o.size_);
    for (const Binding& b : o) push_back(b);
  }
  Binding* data_ = local();
  size_t size_ = 0, capacity_ = kInline;
  alignas(Binding) unsigned char storage_[kInline * sizeof(Binding)];
};

class Context : public std::__enable_shared_from_this<Context, __gnu_cxx::_S_single> {
 public:
  explicit Context(LocalPtr<const Context> parentContext) : parent(std::move(parentContext)) {}

  LocalPtr<const Context> parent;
  BindingList vars;
  const ScopeTable* defs = nullptr;
  /// Contexts of `use`d files, consulted after `defs` (file contexts only).
  std::vector<LocalPtr<const Context>> used;
  /// Set on a user module's context: the instantiation that called it and the context the
  /// instantiation was evaluated in (children() evaluates there).
  const ast::ModuleInstantiation* instantiation = nullptr;
  LocalPtr<const Context> callerContext;
  bool hasDollar = false;
  /// The context of a `use`d file (re-created, assignments evaluated, for each call into it).
  bool library = false;

  const Value* find(Sym s) const {
    for (const Binding& b : vars)
      if (b.sym == s) return &b.value;
    return nullptr;
  }
  /// Binds or rebinds `s` in this frame.
  void set(Sym s, Value v, bool dollar) {
    if (dollar) hasDollar = true;
    for (Binding& b : vars)
      if (b.sym == s) {
        b.value = std::move(v);
        return;
      }
    vars.push_back(Binding{s, std::move(v)});
  }
  /// Binds `s` without looking for an existing binding (caller knows it is new).
  void add(Sym s, Value v, bool dollar) {
    if (dollar) hasDollar = true;
    vars.push_back(Binding{s, std::move(v)});
  }
};
using ContextPtr = LocalPtr<Context>;
using ConstContextPtr = LocalPtr<const Context>;
inline ContextPtr makeContext(ConstContextPtr parent) {
  return makeLocal<Context>(std::move(parent));
}

}  // namespace scad
