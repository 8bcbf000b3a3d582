// The tree-walking evaluator: expressions to Values, module instantiations to Nodes.
//
// Why it looks the way it does:
//  - Names are interned once per AST string (keyed by the string's address, the AST being
//    immutable) so scopes are flat vectors of (int, Value) and a lookup never hashes a string.
//  - Function bodies run in a loop that follows ternaries, let, assert and echo in tail
//    position and turns a self-call there into a rebinding, as OpenSCAD 2021.01 does (and with
//    its limit of 1,000,000 tail calls).
//  - Recursion depth is measured explicitly (a budget of "stack units" calibrated against
//    openscad's own limits), and run() evaluates on a thread with a large stack, so deep
//    recursion ends in OpenSCAD's "Recursion detected" error, never in a native overflow.
//  - Errors that stop evaluation (failed assert, recursion) are a C++ exception (EvalError)
//    that every call site on the way out catches to print its TRACE line.
#pragma once

#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "context.h"
#include "grammar/grammar.h"
#include "interpreter/interpreter.h"
#include "log.h"
#include "value.h"

#if __has_include("builtin_functions.h")
#include "builtin_functions.h"
#else
// Until the values engineer's builtin_functions.h lands: its announced contract.
namespace scad {
struct CallArgument {
  std::string name;
  Value value;
};
using Arguments = std::vector<CallArgument>;
using BuiltinFunction = Value (*)(const Arguments&, Log&, const ast::Location&);
BuiltinFunction findBuiltinFunction(const std::string& name);
}  // namespace scad
#define SCAD_NO_BUILTIN_FUNCTIONS 1
#endif

namespace scad {

/// Thrown to stop evaluation after the ERROR line was printed. Each enclosing call site
/// prints one "TRACE: called by ..." line while traceDepth lasts (openscad prints 12).
struct EvalError {
  int traceDepth = 12;
};

class Evaluator;

/// An open-addressing map from AST string addresses to symbols: the hottest lookup of the
/// evaluator, cheaper than std::unordered_map's node chains.
class SymbolCache {
 public:
  SymbolCache() : keys_(1024, nullptr), values_(1024, 0) {}
  /// The symbol cached for `key`, or -1.
  Sym find(const std::string* key) const {
    size_t mask = keys_.size() - 1;
    for (size_t i = hash(key) & mask;; i = (i + 1) & mask) {
      if (keys_[i] == key) return values_[i];
      if (!keys_[i]) return -1;
    }
  }
  void insert(const std::string* key, Sym value) {
    if ((count_ + 1) * 2 > keys_.size()) grow();
    size_t mask = keys_.size() - 1;
    size_t i = hash(key) & mask;
    while (keys_[i] && keys_[i] != key) i = (i + 1) & mask;
    if (!keys_[i]) ++count_;
    keys_[i] = key;
    values_[i] = value;
  }

 private:
  static size_t hash(const std::string* p) {
    uint64_t x = reinterpret_cast<uintptr_t>(p);
    x ^= x >> 29;
    x *= 0x9E3779B97F4A7C15ULL;
    return size_t(x >> 20);
  }
  void grow() {
    std::vector<const std::string*> keys;
    std::vector<Sym> values;
    keys.swap(keys_);
    values.swap(values_);
    keys_.assign(keys.size() * 2, nullptr);
    values_.assign(keys.size() * 2, 0);
    count_ = 0;
    for (size_t i = 0; i < keys.size(); ++i)
      if (keys[i]) insert(keys[i], values[i]);
  }
  std::vector<const std::string*> keys_;
  std::vector<Sym> values_;
  size_t count_ = 0;
};

/// A builtin module: turns its evaluated arguments (and its children, which it instantiates
/// through the evaluator) into a node.
using BuiltinModule = NodePtr (*)(Evaluator& ev, const ast::ModuleInstantiation& inst,
                                  const Arguments& args, const ContextPtr& ctx);
/// The builtin module with this name, or null (builtin_modules.cpp).
BuiltinModule findBuiltinModule(const std::string& name);
/// Warns "More than one Root Modifier (!)" at a `!` instantiation after the first one met
/// (builtin_modules.cpp; instantiate() calls it before a builtin runs, after a user module's
/// body).
void noteRootModifier(Evaluator& ev, const ast::ModuleInstantiation& inst);

class Evaluator {
 public:
  Evaluator(Log& log, std::string mainFile);

  Log& log() { return log_; }

  // ---- names
  Sym intern(const std::string& name);
  /// Interned symbol of a string stored in the AST (cached by address).
  Sym sym(const std::string& astString) {
    Sym s = symCache_.find(&astString);
    if (s >= 0) return s;
    s = intern(astString);
    symCache_.insert(&astString, s);
    return s;
  }

  /// Interned symbol of an identifier's text / an assignment's name, cached on the node.
  Sym sym(const ast::Expr& e) {
    if (e.symOwner == tag_) return e.sym;
    e.sym = sym(e.text);
    e.symOwner = tag_;
    return e.sym;
  }
  Sym sym(const ast::Assignment& a) {
    if (a.symOwner == tag_) return a.sym;
    a.sym = sym(a.name);
    a.symOwner = tag_;
    return a.sym;
  }

  /// Records every name a file can bind as a variable or define as a function, so calls of
  /// builtins skip the variable and definition lookups that cannot succeed.
  void scanNames(const ast::File& file);
  const std::string& name(Sym s) const { return names_[s]; }
  bool isDollar(Sym s) const { return dollar_[s] != 0; }
  const ScopeTable& table(const ast::Scope& scope);

  // ---- contexts
  /// The builtin root context ($fn, $fa, ..., PI).
  ContextPtr makeRootContext();
  /// A file's context: its scope's definitions, its used libraries, its hoisted assignments
  /// evaluated (assignments given explicitly, e.g. with -D merged in).
  ContextPtr makeFileContext(const ast::Scope& scope, const ConstContextPtr& parent,
                             const std::vector<ScopeTable::Hoisted>* assignmentsOverride,
                             std::vector<ConstContextPtr> used, bool library = false);
  /// Looks up a variable: `$` names through the dynamic stack, others lexically.
  /// Warns "Ignoring unknown variable" when absent (unless silent) and returns undef.
  Value lookupVariable(Sym s, const Context& c, const ast::Location& loc, bool silent = false);

  // ---- expressions
  Value eval(const ast::Expr& e, const ContextPtr& c) {
    // Leaves inline: numbers and variables found lexically (most evaluations are these).
    if (e.kind == ast::ExprKind::Number) return Value(e.number);
    if (const Value* v = lookupRef(e, c.get())) return *v;
    return evalNode(e, c);
  }

  // ---- instantiation
  /// Instantiates one statement in `c`, appending its node (if any) to `out`.
  void instantiate(const ast::ModuleInstantiation& inst, const ContextPtr& c,
                   std::vector<NodePtr>& out);
  /// Evaluates a scope (its assignments, then its instantiations) in a new context under
  /// `parent` and appends the resulting nodes to `out`.
  void evalScope(const ast::Scope& scope, const ContextPtr& parent, std::vector<NodePtr>& out);
  /// Instantiates the children of a builtin module instantiation, in `ctx`.
  std::vector<NodePtr> instantiateChildren(const ast::ModuleInstantiation& inst,
                                           const ContextPtr& ctx);
  /// Evaluates call arguments in `c` (names kept, empty for positional).
  Arguments evalArguments(const ast::AssignmentList& args, const ContextPtr& c);
  /// Looks up a `$` variable (fn/fa/fs for builtin modules), silently.
  Value dynamicValue(const char* name);

  /// Module instantiation names currently active, innermost last (parent_module, ...).
  const std::vector<std::string>& moduleStack() const { return moduleStack_; }

  /// Pushes a context that binds `$` variables onto the dynamic stack while alive.
  class DynamicScope {
   public:
    DynamicScope(Evaluator& ev, const Context* c) : ev_(ev), pushed_(c && c->hasDollar) {
      if (pushed_) ev_.dynamic_.push_back(c);
    }
    ~DynamicScope() {
      if (pushed_) ev_.dynamic_.pop_back();
    }
    DynamicScope(const DynamicScope&) = delete;
    DynamicScope& operator=(const DynamicScope&) = delete;

   private:
    Evaluator& ev_;
    bool pushed_;
  };

  /// Emits an ERROR (with location) and throws EvalError.
  [[noreturn]] void fail(const std::string& text, const ast::Location& loc);
  /// ERROR/TRACE lines name the file printed as `displayName` as `errorName` instead.
  void setErrorFileName(const std::string& displayName, std::string errorName);
  /// Prints a TRACE line for an EvalError passing through a call site.
  void trace(EvalError& e, const std::string& calleeName, const ast::Location& loc);

 private:
  friend class DynamicScope;
  struct CallArgs;

  /// eval() of everything but the inline leaves.
  Value evalNode(const ast::Expr& e, const ContextPtr& c);
  /// "Expression nested too deeply": reports it and throws (past kMaxExprDepth levels).
  [[noreturn]] __attribute__((noinline, cold)) void exprTooDeep(const ast::Location& loc);
  /// The bound value of a plain (not `$`) variable reference, without copying it; null when
  /// `e` is not one or the variable is unbound (then eval() gives the warning).
  __attribute__((always_inline)) const Value* lookupRef(const ast::Expr& e, const Context* c) {
    if (e.kind != ast::ExprKind::Identifier) return nullptr;
    Sym s = sym(e);
    if (dollar_[s]) return nullptr;
    for (const Context* p = c; p; p = p->parent.get())
      for (const Binding& b : p->vars)
        if (b.sym == s) return &b.value;
    return nullptr;
  }
  static bool isLeaf(const ast::Expr& e) {
    return e.kind == ast::ExprKind::Number || e.kind == ast::ExprKind::Identifier;
  }
  /// Both operands of a binary node are leaves (numbers, variables).
  static bool leafOperands(const ast::Expr& e) {
    return isLeaf(*e.operands[0]) && isLeaf(*e.operands[1]);
  }
  /// A number literal or a variable bound to a number, read without evaluating anything.
  __attribute__((always_inline)) bool leafNumber(const ast::Expr& e, const Context* c,
                                                 double& out) {
    if (e.kind == ast::ExprKind::Number) {
      out = e.number;
      return true;
    }
    const Value* v = lookupRef(e, c);
    if (v && v->isNumber()) {
      out = v->toDouble();
      return true;
    }
    return false;
  }
  /// eval(e, c).toBool(), without making Values for comparisons of two numeric leaves.
  bool evalCondition(const ast::Expr& e, const ContextPtr& c);
  /// evalCondition of a comparison, && or || (kept out of line: evalCondition stays small).
  __attribute__((noinline)) bool evalBinaryCondition(const ast::Expr& e, const ContextPtr& c);
  /// Argument lists for builtin calls, reused (a call does not allocate one).
  std::vector<Arguments> argumentPool_;
  Arguments takeArguments() {
    if (argumentPool_.empty()) return Arguments();
    Arguments a = std::move(argumentPool_.back());
    argumentPool_.pop_back();
    return a;
  }
  void giveBack(Arguments& a) {
    a.clear();
    argumentPool_.push_back(std::move(a));
  }
  BuiltinFunction lenFunction_ = nullptr;

  void instantiateUserModule(const ast::ModuleDefinition& def, const ConstContextPtr& defCtx,
                             const ast::ModuleInstantiation& inst, const ContextPtr& c,
                             std::vector<NodePtr>& out);
  void instantiateChildrenStatement(const ast::ModuleInstantiation& inst, const ContextPtr& c,
                                    std::vector<NodePtr>& out);
  void instantiateFor(const ast::ModuleInstantiation& inst, const ContextPtr& c,
                      std::vector<NodePtr>& out, bool intersection);
  void forLoop(const ast::AssignmentList& args, size_t index, const ContextPtr& c,
               const ast::Location& loc, const std::function<void(const ContextPtr&)>& body);
  void evalHoisted(const ScopeTable& t, Context& c);
  /// Sequential assignments of let / let statements into `c` (duplicates warned, ignored).
  void assignSequential(const ast::AssignmentList& args, const ContextPtr& c);

  const ast::FunctionDefinition* findFunction(Sym s, const Context& c, ConstContextPtr& where);
  const ast::ModuleDefinition* findModule(Sym s, const Context& c, ConstContextPtr& where);
  const Context* findModuleContext(const Context& c);
  ConstContextPtr freshLibraryContext(const Context& lib);

  Value evalCall(const ast::Expr& e, const ContextPtr& c);
  /// `self` is the symbol the function was called by (-1 for an anonymous call): a call of
  /// that name in tail position loops instead of recursing.
  Value callFunction(const std::string& fname, Sym self, const ast::AssignmentList& params,
                     const ast::Expr* body, const ConstContextPtr& defCtx,
                     const ast::Expr& callExpr, const ContextPtr& caller,
                     const ast::Location& tailLimitLoc);
  void bindParameters(Context& fc, const ast::AssignmentList& params, const ConstContextPtr& defCtx,
                      const ast::AssignmentList& callArgs, const ContextPtr& caller,
                      const ast::Location& callLoc);
  Value evalVector(const ast::Expr& e, const ContextPtr& c);
  void evalListElement(const ast::Expr& e, const ContextPtr& c, ValueList& out);
  void lcFor(const ast::Expr& e, size_t var, const ContextPtr& c, ValueList& out);
  void doEcho(const ast::AssignmentList& args, const ContextPtr& c);
  void doAssert(const ast::AssignmentList& args, const ContextPtr& c, const ast::Location& loc,
                const char* traceName);
  Value callParentModule(const Arguments& args, const ast::Location& loc);

  /// Iterates a for-loop value (range, vector, string, other), calling f for each element.
  /// Returns false after the "too many elements" warning.
  template <typename F>
  bool iterate(const Value& v, const ast::Location& loc, F&& f);

  void enterFrame(int units, const char* kind, const std::string& fname, const ast::Location& loc);

  Log& log_;
  /// This evaluator's tag in the AST's symbol caches (unique per Evaluator in the process).
  unsigned tag_;
  std::string mainFile_;
  std::vector<std::string> names_;
  std::vector<char> dollar_;  // by Sym: the name starts with '$'
  std::unordered_map<std::string, Sym> internTable_;
  SymbolCache symCache_;
  bool scanned_ = false;
  std::vector<char> variableName_, functionName_;  // by Sym, filled by scanNames
  std::vector<BuiltinFunction> builtinCache_;      // by Sym
  std::vector<char> builtinLooked_;
  void scanScope(const ast::Scope& scope);
  void scanExpr(const ast::Expr& e);
  void markVariable(const std::string& name);
  bool maybeVariable(Sym s) const {
    return !scanned_ || (size_t(s) < variableName_.size() && variableName_[s]);
  }
  bool maybeFunction(Sym s) const {
    return !scanned_ || (size_t(s) < functionName_.size() && functionName_[s]);
  }
  BuiltinFunction builtin(Sym s);
  std::unordered_map<const ast::Scope*, std::unique_ptr<ScopeTable>> tables_;
  std::unordered_map<const ast::Expr*, Value> literals_;
  std::vector<const Context*> dynamic_;
  std::vector<std::string> moduleStack_;
  long stackUnits_ = 0;
  int exprDepth_ = 0;
  int childDeprecationShown_ = 0;
  std::unordered_map<std::string, std::string> errorNames_;
  void messageAt(Severity s, const std::string& text, const ast::Location& loc);

 public:
  // Frequently used symbols.
  Sym symFn, symFa, symFs, symChildren, symParentModules, symParentModule, symIsUndef;
};

}  // namespace scad
