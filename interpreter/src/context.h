// The evaluator's environments. A Context is one lexical frame: the variables bound in it
// (parameters, scope assignments, let/for bindings, `$` variables set there) and the function
// and module definitions of the scope it evaluates. Ordinary names resolve through `parent`
// (lexical); `$` names resolve through the evaluator's stack of active contexts (dynamic), as
// OpenSCAD 2021.01 does.
//
// Names are interned to small integers (Sym) once per AST node, so a lookup is a scan of a
// few ints in a flat vector; frames are heap objects only because closures may keep them.
#pragma once

#include <memory>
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

class Context : public std::enable_shared_from_this<Context> {
 public:
  explicit Context(std::shared_ptr<const Context> parentContext)
      : parent(std::move(parentContext)) {}

  std::shared_ptr<const Context> parent;
  std::vector<Binding> vars;
  const ScopeTable* defs = nullptr;
  /// Contexts of `use`d files, consulted after `defs` (file contexts only).
  std::vector<std::shared_ptr<const Context>> used;
  /// Set on a user module's context: the instantiation that called it and the context the
  /// instantiation was evaluated in (children() evaluates there).
  const ast::ModuleInstantiation* instantiation = nullptr;
  std::shared_ptr<const Context> callerContext;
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
using ContextPtr = std::shared_ptr<Context>;
using ConstContextPtr = std::shared_ptr<const Context>;

}  // namespace scad
