// The evaluator: see evaluator.h for the design notes.
#include "evaluator.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>

namespace scad {

#ifdef SCAD_NO_BUILTIN_FUNCTIONS
BuiltinFunction findBuiltinFunction(const std::string&) { return nullptr; }
#endif

namespace {

// Stack budget, calibrated against openscad 2021.01 on Debian (8 MB stack): a plain
// recursive function fails at a depth of about 8,600 calls, a recursive module whose body is
// an `if` at about 3,460 levels (two instantiations per level), calls nested in arguments
// (f(f(f(...)))) at about 690.
constexpr long kStackBudget = 8600L * 100;
constexpr int kFunctionUnits = 100;
constexpr int kModuleUnits = 124;  // per instantiation (user module, if, for, ...)
// Evaluating call arguments: openscad fails near 684 calls nested in each other's arguments,
// and near 4,600 levels of a recursion through a builtin's arguments (concat(f(n - 1), ...)).
constexpr int kArgumentUnits = 1157;
constexpr int kBuiltinArgumentUnits = 87;
// Expression nesting beyond this depth is an error rather than a native stack overflow.
constexpr int kMaxExprDepth = 200000;
// openscad's limits on loops.
constexpr uint64_t kMaxLoopElements = 1000000;
constexpr unsigned kMaxTailCalls = 1000000;
constexpr unsigned kMaxCForIterations = 1000000;

// Non-owning pointer to an AST node: the AST outlives every Value made during a run.
std::shared_ptr<const ast::Expr> alias(const ast::Expr& e) {
  return std::shared_ptr<const ast::Expr>(std::shared_ptr<const ast::Expr>(), &e);
}

// The element count openscad 2021.01 prints in "too many elements (N)": the count itself
// while it fits in 32 bits, then its 32-bit saturation, then the step count modulo 2^32
// (what its unsigned conversions produce).
uint64_t printedElementCount(uint64_t n) {
  const uint64_t max32 = 4294967295ULL;
  if (n <= max32) return n;
  uint64_t steps = n - 1;
  if (steps <= max32 + 1) return max32;
  return steps & max32;
}

// fmod, exact and faster for integers below 2^52: their remainder in 64-bit integers is
// fmod's result (sign of the dividend; a zero keeps the dividend's sign). The integer tests
// are conversions: without SSE4.1 (baseline x86-64) each std::trunc is a long inline sequence.
double fastFmod(double x, double y) {
  const double limit = 4503599627370496.0;  // 2^52
  if (x > -limit && x < limit && y > -limit && y < limit) {
    int64_t xi = static_cast<int64_t>(x), yi = static_cast<int64_t>(y);
    if (static_cast<double>(xi) == x && static_cast<double>(yi) == y && yi != 0) {
      int64_t r = xi % yi;
      return r == 0 ? std::copysign(0.0, x) : static_cast<double>(r);
    }
  }
  return std::fmod(x, y);
}

bool isLiteralNumber(const ast::Expr& e) {
  if (e.kind == ast::ExprKind::Number) return true;
  return e.kind == ast::ExprKind::Unary && (e.op == ast::Op::Negate || e.op == ast::Op::Plus) &&
         isLiteralNumber(*e.operands[0]);
}

// An expression whose evaluation cannot print anything or fail: literals, negated numbers and
// vectors of such (a default value the call overrides need not be evaluated).
bool isConstant(const ast::Expr& e) {
  using K = ast::ExprKind;
  switch (e.kind) {
    case K::Number:
    case K::Bool:
    case K::String:
    case K::Undef:
      return true;
    case K::Unary:
      return isLiteralNumber(e);
    case K::Vector:
      for (const auto& o : e.operands)
        if (!o || !isConstant(*o)) return false;
      return true;
    default:
      return false;
  }
}

struct UnitsGuard {
  long& units;
  int amount;
  ~UnitsGuard() { units -= amount; }
};

// One level of expression nesting (evalNode, evalBinaryCondition) for its lifetime.
struct ExprDepth {
  int& d;
  ~ExprDepth() { --d; }
};

struct DynamicMark {
  std::vector<const Context*>& stack;
  size_t size;
  ~DynamicMark() {
    if (stack.size() != size) stack.resize(size);
  }
};

}  // namespace

// ---------------------------------------------------------------- names and tables

namespace {
std::atomic<unsigned> evaluatorTags{0};
}

Evaluator::Evaluator(Log& log, std::string mainFile)
    : log_(log), tag_(++evaluatorTags), mainFile_(std::move(mainFile)) {
  symFn = intern("$fn");
  symFa = intern("$fa");
  symFs = intern("$fs");
  symChildren = intern("$children");
  symParentModules = intern("$parent_modules");
  symParentModule = intern("parent_module");
  symIsUndef = intern("is_undef");
  lenFunction_ = findBuiltinFunction("len");
}

Sym Evaluator::intern(const std::string& name) {
  auto it = internTable_.find(name);
  if (it != internTable_.end()) return it->second;
  Sym s = Sym(names_.size());
  names_.push_back(name.empty() ? std::string(" ") : name);
  dollar_.push_back(!name.empty() && name[0] == '$');
  internTable_.emplace(name, s);
  return s;
}

void Evaluator::markVariable(const std::string& name) {
  if (name.empty()) return;
  Sym s = intern(name);
  if (variableName_.size() <= size_t(s)) variableName_.resize(size_t(s) + 1, 0);
  variableName_[s] = 1;
}

void Evaluator::scanExpr(const ast::Expr& e) {
  for (const auto& a : e.args) {
    markVariable(a.name);
    if (a.expr) scanExpr(*a.expr);
  }
  for (const auto& a : e.args2) {
    markVariable(a.name);
    if (a.expr) scanExpr(*a.expr);
  }
  for (const auto& o : e.operands)
    if (o) scanExpr(*o);
}

void Evaluator::scanScope(const ast::Scope& scope) {
  for (const auto& a : scope.assignments) {
    markVariable(a.name);
    if (a.expr) scanExpr(*a.expr);
  }
  for (const auto& f : scope.functions) {
    Sym s = intern(f->name);
    if (functionName_.size() <= size_t(s)) functionName_.resize(size_t(s) + 1, 0);
    functionName_[s] = 1;
    for (const auto& p : f->params) {
      markVariable(p.name);
      if (p.expr) scanExpr(*p.expr);
    }
    if (f->body) scanExpr(*f->body);
  }
  for (const auto& m : scope.modules) {
    for (const auto& p : m->params) {
      markVariable(p.name);
      if (p.expr) scanExpr(*p.expr);
    }
    if (m->body) scanScope(*m->body);
  }
  for (const auto& inst : scope.children) {
    for (const auto& a : inst->args) {
      markVariable(a.name);
      if (a.expr) scanExpr(*a.expr);
    }
    if (inst->scope) scanScope(*inst->scope);
    if (inst->elseScope) scanScope(*inst->elseScope);
  }
}

void Evaluator::scanNames(const ast::File& file) {
  if (!scanned_) {
    for (const char* n : {"$fn", "$fa", "$fs", "$t", "$preview", "$vpr", "$vpt", "$vpd", "$vpf",
                          "PI", "$children", "$parent_modules"})
      markVariable(n);
  }
  scanned_ = true;
  scanScope(file.scope);
}

BuiltinFunction Evaluator::builtin(Sym s) {
  if (builtinLooked_.size() <= size_t(s)) {
    builtinLooked_.resize(names_.size() + 1, 0);
    builtinCache_.resize(names_.size() + 1, nullptr);
  }
  if (!builtinLooked_[s]) {
    builtinLooked_[s] = 1;
    builtinCache_[s] = findBuiltinFunction(names_[s]);
  }
  return builtinCache_[s];
}

const ScopeTable& Evaluator::table(const ast::Scope& scope) {
  auto it = tables_.find(&scope);
  if (it != tables_.end()) return *it->second;
  auto t = std::make_unique<ScopeTable>();
  for (const auto& f : scope.functions) t->functions[sym(f->name)] = f.get();
  for (const auto& m : scope.modules) t->modules[sym(m->name)] = m.get();
  std::unordered_map<Sym, size_t> position;
  for (const ast::Assignment& a : scope.assignments) {
    Sym s = sym(a);
    auto p = position.find(s);
    if (p == position.end()) {
      position.emplace(s, t->assignments.size());
      bool dollar = isDollar(s);
      if (dollar) t->hasDollarAssignment = true;
      t->assignments.push_back(ScopeTable::Hoisted{s, dollar, &a});
    } else {
      t->assignments[p->second].assignment = &a;
    }
  }
  const ScopeTable& ref = *t;
  tables_.emplace(&scope, std::move(t));
  return ref;
}

// ---------------------------------------------------------------- contexts

ContextPtr Evaluator::makeRootContext() {
  auto root = makeContext(ConstContextPtr());
  root->add(symFn, Value(0.0), true);
  root->add(symFa, Value(12.0), true);
  root->add(symFs, Value(2.0), true);
  root->add(intern("$t"), Value(0.0), true);
  root->add(intern("$preview"), Value(true), true);
  ValueList zero{Value(0.0), Value(0.0), Value(0.0)};
  root->add(intern("$vpr"), Value(zero), true);
  root->add(intern("$vpt"), Value(zero), true);
  root->add(intern("$vpd"), Value(500.0), true);
  root->add(intern("$vpf"), Value(22.5), true);
  root->add(intern("PI"), Value(M_PI), false);
  dynamic_.push_back(root.get());
  return root;
}

ContextPtr Evaluator::makeFileContext(const ast::Scope& scope, const ConstContextPtr& parent,
                                      const std::vector<ScopeTable::Hoisted>* assignments,
                                      std::vector<ConstContextPtr> used, bool library) {
  auto c = makeContext(parent);
  const ScopeTable& t = table(scope);
  c->defs = &t;
  c->used = std::move(used);
  c->library = library;
  if (library) return c;  // evaluated afresh for each call into it
  const auto& list = assignments ? *assignments : t.assignments;
  for (const auto& h : list)
    if (h.dollar) c->hasDollar = true;
  // The file context stays on the dynamic stack for the whole run (run() owns the order).
  if (c->hasDollar) dynamic_.push_back(c.get());
  for (const auto& h : list) {
    Value v = h.assignment->expr ? eval(*h.assignment->expr, c) : Value();
    c->set(h.sym, std::move(v), h.dollar);
  }
  return c;
}

ConstContextPtr Evaluator::freshLibraryContext(const Context& lib) {
  // openscad evaluates a used file's top-level assignments again for every call into it,
  // with that file's context on the dynamic stack (the caller pops it, see DynamicMark).
  auto c = makeContext(lib.parent);
  c->defs = lib.defs;
  c->used = lib.used;
  c->library = true;
  c->hasDollar = lib.defs->hasDollarAssignment;
  if (c->hasDollar) dynamic_.push_back(c.get());
  evalHoisted(*lib.defs, *c);
  return c;
}

Value Evaluator::lookupVariable(Sym s, const Context& c, const ast::Location& loc, bool silent) {
  if (isDollar(s) && s != symChildren) {
    for (size_t i = dynamic_.size(); i-- > 0;)
      if (const Value* v = dynamic_[i]->find(s)) return *v;
  } else {
    for (const Context* p = &c; p; p = p->parent.get())
      if (const Value* v = p->find(s)) return *v;
  }
  if (!silent) log_.warning("Ignoring unknown variable '" + names_[s] + "'", loc);
  return Value();
}

Value Evaluator::dynamicValue(const char* n) {
  Sym s = intern(n);
  for (size_t i = dynamic_.size(); i-- > 0;)
    if (const Value* v = dynamic_[i]->find(s)) return *v;
  return Value();
}

const ast::FunctionDefinition* Evaluator::findFunction(Sym s, const Context& c,
                                                       ConstContextPtr& where) {
  for (const Context* p = &c; p; p = p->parent.get()) {
    if (p->defs) {
      auto it = p->defs->functions.find(s);
      if (it != p->defs->functions.end()) {
        where = p->shared_from_this();
        return it->second;
      }
    }
    for (auto u = p->used.rbegin(); u != p->used.rend(); ++u) {
      const Context& lib = **u;
      auto it = lib.defs ? lib.defs->functions.find(s) : decltype(lib.defs->functions.end()){};
      if (lib.defs && it != lib.defs->functions.end()) {
        where = freshLibraryContext(lib);
        return it->second;
      }
    }
  }
  return nullptr;
}

const ast::ModuleDefinition* Evaluator::findModule(Sym s, const Context& c,
                                                   ConstContextPtr& where) {
  for (const Context* p = &c; p; p = p->parent.get()) {
    if (p->defs) {
      auto it = p->defs->modules.find(s);
      if (it != p->defs->modules.end()) {
        where = p->shared_from_this();
        return it->second;
      }
    }
    for (auto u = p->used.rbegin(); u != p->used.rend(); ++u) {
      const Context& lib = **u;
      if (!lib.defs) continue;
      auto it = lib.defs->modules.find(s);
      if (it != lib.defs->modules.end()) {
        where = freshLibraryContext(lib);
        return it->second;
      }
    }
  }
  return nullptr;
}

const Context* Evaluator::findModuleContext(const Context& c) {
  for (const Context* p = &c; p; p = p->parent.get())
    if (p->instantiation) return p;
  return nullptr;
}

// ---------------------------------------------------------------- diagnostics

void Evaluator::setErrorFileName(const std::string& displayName, std::string errorName) {
  errorNames_[displayName] = std::move(errorName);
}

void Evaluator::messageAt(Severity s, const std::string& text, const ast::Location& loc) {
  // openscad names a used library's file relative to the library's own folder in ERROR and
  // TRACE lines (warnings name it relative to the main file).
  if (!errorNames_.empty() && loc.file) {
    auto it = errorNames_.find(log_.displayName(*loc.file));
    if (it != errorNames_.end()) {
      log_.message(s, text + " in file " + it->second + ", line " + std::to_string(loc.firstLine));
      return;
    }
  }
  log_.message(s, text, &loc);
}

void Evaluator::fail(const std::string& text, const ast::Location& loc) {
  messageAt(Severity::Error, text, loc);
  throw EvalError{};
}

void Evaluator::trace(EvalError& e, const std::string& calleeName, const ast::Location& loc) {
  if (e.traceDepth > 0) {
    messageAt(Severity::Trace, "called by '" + calleeName + "'", loc);
    e.traceDepth--;
  }
}

void Evaluator::enterFrame(int units, const char* kind, const std::string& fname,
                           const ast::Location& loc) {
  if (stackUnits_ + units > kStackBudget)
    fail(std::string("Recursion detected calling ") + kind + " '" + fname + "'", loc);
  stackUnits_ += units;
}

// ---------------------------------------------------------------- expressions

template <typename F>
bool Evaluator::iterate(const Value& v, const ast::Location& loc, F&& f) {
  switch (v.type()) {
    case ValueType::Range: {
      const RangeValue& r = v.range();
      uint64_t n = r.numValues();
      // openscad's 32-bit step count wraps to a single value for astronomically long ranges.
      if (r.step != 0 && (r.end - r.begin) / r.step >= 9223372036854775808.0) n = 1;
      if (n >= kMaxLoopElements) {
        log_.warning("Bad range parameter in for statement: too many elements (" +
                         std::to_string(printedElementCount(n)) + ")",
                     loc);
        return false;
      }
      for (uint64_t i = 0; i < n; ++i) f(Value(i == 0 ? r.begin : r.at(i)));
      return true;
    }
    case ValueType::Vector: {
      Value keep = v;  // the loop body may drop the last other reference
      for (const Value& x : keep.vec()) f(x);
      return true;
    }
    case ValueType::String: {
      const std::string& s = v.str();
      size_t i = 0;
      while (i < s.size()) {
        size_t len = 1;
        unsigned char ch = static_cast<unsigned char>(s[i]);
        if (ch >= 0xF0)
          len = 4;
        else if (ch >= 0xE0)
          len = 3;
        else if (ch >= 0xC0)
          len = 2;
        if (i + len > s.size()) len = s.size() - i;
        f(Value(s.substr(i, len)));
        i += len;
      }
      return true;
    }
    case ValueType::Undef:
      return true;
    default:
      f(v);
      return true;
  }
}

namespace {
// Number-number binary operators (all but And/Or); false for an operator that is not one.
__attribute__((always_inline)) inline bool numericBinary(ast::Op op, double x, double y,
                                                         Value& out) {
  switch (op) {
    case ast::Op::Add:
      out = Value(x + y);
      return true;
    case ast::Op::Subtract:
      out = Value(x - y);
      return true;
    case ast::Op::Multiply:
      out = Value(x * y);
      return true;
    case ast::Op::Less:
      out = Value(x < y);
      return true;
    case ast::Op::LessEqual:
      out = Value(x <= y);
      return true;
    case ast::Op::Greater:
      out = Value(x > y);
      return true;
    case ast::Op::GreaterEqual:
      out = Value(x >= y);
      return true;
    case ast::Op::Equal:
      out = Value(x == y);
      return true;
    case ast::Op::NotEqual:
      out = Value(x != y);
      return true;
    case ast::Op::Divide:
      out = Value(x / y);
      return true;
    case ast::Op::Modulo:
      out = Value(fastFmod(x, y));
      return true;
    default:
      return false;
  }
}

inline bool numericCompare(ast::Op op, double x, double y, bool& out) {
  switch (op) {
    case ast::Op::Less:
      out = x < y;
      return true;
    case ast::Op::LessEqual:
      out = x <= y;
      return true;
    case ast::Op::Greater:
      out = x > y;
      return true;
    case ast::Op::GreaterEqual:
      out = x >= y;
      return true;
    case ast::Op::Equal:
      out = x == y;
      return true;
    case ast::Op::NotEqual:
      out = x != y;
      return true;
    default:
      return false;
  }
}
}  // namespace

bool Evaluator::evalCondition(const ast::Expr& e, const ContextPtr& c) {
  if (e.kind == ast::ExprKind::Binary && leafOperands(e)) {
    double x, y;
    bool r;
    if (leafNumber(*e.operands[0], c.get(), x) && leafNumber(*e.operands[1], c.get(), y) &&
        numericCompare(e.op, x, y, r))
      return r;
  }
  if (e.kind == ast::ExprKind::Binary && e.op >= ast::Op::Or && e.op <= ast::Op::GreaterEqual)
    return evalBinaryCondition(e, c);
  return eval(e, c).toBool();
}

bool Evaluator::evalBinaryCondition(const ast::Expr& e, const ContextPtr& c) {
  // What evalNode does for these operators, followed by toBool(), without the Value between.
  ExprDepth depth{++exprDepth_};
  if (exprDepth_ > kMaxExprDepth) exprTooDeep(e.loc);
  if (e.op == ast::Op::Or)
    return evalCondition(*e.operands[0], c) || evalCondition(*e.operands[1], c);
  if (e.op == ast::Op::And)
    return evalCondition(*e.operands[0], c) && evalCondition(*e.operands[1], c);
  Value a = eval(*e.operands[0], c);
  Value b = eval(*e.operands[1], c);
  bool r;
  if (a.isNumber() && b.isNumber() && numericCompare(e.op, a.toDouble(), b.toDouble(), r)) return r;
  return binaryOp(e.op, a, b, log_, e.loc).toBool();
}

void Evaluator::exprTooDeep(const ast::Location& loc) {
  exprDepth_ = 0;  // let the error path evaluate what it needs
  log_.message(Severity::Error, "Expression nested too deeply", &loc);
  throw EvalError{};
}

Value Evaluator::evalNode(const ast::Expr& e, const ContextPtr& c) {
  ExprDepth depth{++exprDepth_};
  if (exprDepth_ > kMaxExprDepth) exprTooDeep(e.loc);
  using K = ast::ExprKind;
  switch (e.kind) {
    case K::Undef:
      return Value();
    case K::Bool:
      return Value(e.boolValue);
    case K::Number:
      return Value(e.number);
    case K::String: {
      auto it = literals_.find(&e);
      if (it != literals_.end()) return it->second;
      Value v(e.text);
      literals_.emplace(&e, v);
      return v;
    }
    case K::Identifier:
      // eval() found no lexical binding of a plain name: a `$` name, or an unknown one.
      return lookupVariable(sym(e), *c, e.loc);
    case K::Vector:
      return evalVector(e, c);
    case K::Range: {
      Value b = eval(*e.operands[0], c);
      double bd, sd = 1, ed;
      if (!b.getDouble(bd)) return Value();
      if (e.operands.size() == 3) {
        Value s = eval(*e.operands[1], c);
        Value en = eval(*e.operands[2], c);
        if (!s.getDouble(sd) || !en.getDouble(ed)) return Value();
        // openscad checks the direction only of ranges written with literal numbers.
        if (isLiteralNumber(*e.operands[0]) && isLiteralNumber(*e.operands[1]) &&
            isLiteralNumber(*e.operands[2])) {
          if (sd > 0 && bd > ed)
            log_.warning("begin is greater than the end, but step is positive", e.loc);
          else if (sd < 0 && bd < ed)
            log_.warning("begin is smaller than the end, but step is negative", e.loc);
        }
        return Value(RangeValue{bd, sd, ed});
      }
      Value en = eval(*e.operands[1], c);
      if (!en.getDouble(ed)) return Value();
      if (bd > ed) {
        log_.message(Severity::Deprecated,
                     "Using ranges of the form [begin:end] with begin value greater than the "
                     "end value is deprecated",
                     &e.loc);
        std::swap(bd, ed);
      }
      return Value(RangeValue{bd, 1.0, ed});
    }
    case K::Unary:
      return unaryOp(e.op, eval(*e.operands[0], c), log_, e.loc);
    case K::Binary: {
      if (e.op == ast::Op::And) {
        if (!evalCondition(*e.operands[0], c)) return Value(false);
        return Value(evalCondition(*e.operands[1], c));
      }
      if (e.op == ast::Op::Or) {
        if (evalCondition(*e.operands[0], c)) return Value(true);
        return Value(evalCondition(*e.operands[1], c));
      }
      if (leafOperands(e)) {
        double x, y;
        Value r;
        if (leafNumber(*e.operands[0], c.get(), x) && leafNumber(*e.operands[1], c.get(), y) &&
            numericBinary(e.op, x, y, r))
          return r;
      }
      Value a = eval(*e.operands[0], c);
      Value b = eval(*e.operands[1], c);
      if (a.isNumber() && b.isNumber()) {
        Value r;
        if (numericBinary(e.op, a.toDouble(), b.toDouble(), r)) return r;
      }
      return binaryOp(e.op, a, b, log_, e.loc);
    }
    case K::Ternary:
      return eval(*e.operands[evalCondition(*e.operands[0], c) ? 1 : 2], c);
    case K::Call:
      return evalCall(e, c);
    case K::Index: {
      // v[i] of a vector variable and a numeric leaf: no copy of the vector (indexOp's rules).
      if (const Value* base = lookupRef(*e.operands[0], c.get())) {
        double d;
        if (base->isVector() && leafNumber(*e.operands[1], c.get(), d)) {
          if (!(d > -1) || d >= 18446744073709551616.0) return Value();
          const ValueList& list = base->vec();
          uint64_t i = static_cast<uint64_t>(d);
          return i < list.size() ? list[i] : Value();
        }
      }
      Value v = eval(*e.operands[0], c);
      Value i = eval(*e.operands[1], c);
      return indexOp(v, i, log_, e.loc);
    }
    case K::Member:
      return memberOp(eval(*e.operands[0], c), e.text);
    case K::Let: {
      auto lc = makeContext(c);
      DynamicMark mark{dynamic_, dynamic_.size()};
      assignSequential(e.args, lc);
      return eval(*e.operands[0], lc);
    }
    case K::Assert:
      doAssert(e.args, c, e.loc, nullptr);
      return e.operands.empty() ? Value() : eval(*e.operands[0], c);
    case K::Echo:
      doEcho(e.args, c);
      return e.operands.empty() ? Value() : eval(*e.operands[0], c);
    case K::FunctionLiteral:
      return Value(FunctionValue{alias(e), c});
    case K::LcFor:
    case K::LcForC:
    case K::LcIf:
    case K::LcEach:
    case K::LcLet: {
      // Only valid inside a vector; evaluate as a one-element-list context.
      ValueList out;
      evalListElement(e, c, out);
      return Value(std::move(out));
    }
  }
  return Value();
}

void Evaluator::assignSequential(const ast::AssignmentList& args, const ContextPtr& c) {
  for (const ast::Assignment& a : args) {
    if (a.name.empty()) {
      Value v = a.expr ? eval(*a.expr, c) : Value();
      log_.warning("Assignment without variable name " + v.toEchoString(), a.loc);
      continue;
    }
    Sym s = sym(a);
    if (c->find(s)) {
      log_.warning("Ignoring duplicate variable assignment " + a.name + " = " +
                       (a.expr ? printExpr(*a.expr) : std::string("undef")),
                   a.loc);
      continue;
    }
    Value v = a.expr ? eval(*a.expr, c) : Value();
    bool dollar = isDollar(s);
    bool wasDollar = c->hasDollar;
    c->add(s, std::move(v), dollar);
    if (dollar && !wasDollar) dynamic_.push_back(c.get());
  }
}

Value Evaluator::evalVector(const ast::Expr& e, const ContextPtr& c) {
  ValueList out;
  out.reserve(e.operands.size());
  for (const auto& op : e.operands) {
    switch (op->kind) {
      case ast::ExprKind::LcFor:
      case ast::ExprKind::LcForC:
      case ast::ExprKind::LcIf:
      case ast::ExprKind::LcEach:
      case ast::ExprKind::LcLet:
        evalListElement(*op, c, out);
        break;
      default:
        out.push_back(eval(*op, c));
    }
  }
  return Value(std::move(out));
}

void Evaluator::evalListElement(const ast::Expr& e, const ContextPtr& c, ValueList& out) {
  using K = ast::ExprKind;
  switch (e.kind) {
    case K::LcFor:
      lcFor(e, 0, c, out);
      return;
    case K::LcForC: {
      auto lc = makeContext(c);
      DynamicMark mark{dynamic_, dynamic_.size()};
      assignSequential(e.args, lc);
      unsigned counter = 0;
      while (eval(*e.operands[0], lc).toBool()) {
        evalListElement(*e.operands[1], lc, out);
        if (counter++ == kMaxCForIterations) fail("For loop counter exceeded limit", e.loc);
        auto next = makeContext(lc);
        assignSequential(e.args2, next);
        auto updated = makeContext(c);
        updated->vars = lc->vars;
        updated->hasDollar = lc->hasDollar;
        for (Binding& b : next->vars) updated->set(b.sym, std::move(b.value), isDollar(b.sym));
        dynamic_.resize(mark.size);
        lc = std::move(updated);
        if (lc->hasDollar) dynamic_.push_back(lc.get());
      }
      return;
    }
    case K::LcIf: {
      if (evalCondition(*e.operands[0], c))
        evalListElement(*e.operands[1], c, out);
      else if (e.operands.size() > 2)
        evalListElement(*e.operands[2], c, out);
      return;
    }
    case K::LcEach: {
      const ast::Expr& operand = *e.operands[0];
      if (operand.kind >= K::LcFor) {
        // `each` of a comprehension element flattens each element it generates.
        ValueList inner;
        evalListElement(operand, c, inner);
        for (const Value& v : inner) {
          if (v.isVector()) {
            const ValueList& items = v.vec();
            out.insert(out.end(), items.begin(), items.end());
          } else if (v.isRange() || v.isString()) {
            iterate(v, e.loc, [&](const Value& x) { out.push_back(x); });
          } else if (!v.isUndef()) {
            out.push_back(v);
          }
        }
        return;
      }
      Value v = eval(operand, c);
      if (v.isVector()) {
        const ValueList& items = v.vec();
        out.insert(out.end(), items.begin(), items.end());
      } else if (v.isRange() || v.isString()) {
        iterate(v, e.loc, [&](const Value& x) { out.push_back(x); });
      } else if (!v.isUndef()) {
        out.push_back(v);
      }
      return;
    }
    case K::LcLet: {
      auto lc = makeContext(c);
      DynamicMark mark{dynamic_, dynamic_.size()};
      assignSequential(e.args, lc);
      evalListElement(*e.operands[0], lc, out);
      return;
    }
    default:
      out.push_back(eval(e, c));
  }
}

void Evaluator::lcFor(const ast::Expr& e, size_t i, const ContextPtr& ctx, ValueList& out) {
  if (i == e.args.size()) {
    evalListElement(*e.operands[0], ctx, out);
    return;
  }
  const ast::Assignment& a = e.args[i];
  Value seq = a.expr ? eval(*a.expr, ctx) : Value();
  Sym s = sym(a);
  bool dollar = isDollar(s);
  if (i + 1 == e.args.size() && e.operands[0]->kind != ast::ExprKind::LcIf &&
      out.capacity() - out.size() < 64) {
    uint64_t n = seq.isRange() ? seq.range().numValues() : seq.isVector() ? seq.vec().size() : 0;
    if (n < kMaxLoopElements) out.reserve(out.size() + size_t(n));
  }
  ContextPtr lc = makeContext(ctx);
  lc->add(s, Value(), dollar);
  // openscad rebinds the one loop context in place, so function literals made in the loop all
  // see the last value; so do we.
  const ast::Expr& body = *e.operands[0];
  bool last = i + 1 == e.args.size();
  iterate(seq, e.loc, [&](const Value& v) {
    lc->vars[0].value = v;
    DynamicScope ds(*this, lc.get());
    if (last)
      evalListElement(body, lc, out);
    else
      lcFor(e, i + 1, lc, out);
  });
}

void Evaluator::doEcho(const ast::AssignmentList& args, const ContextPtr& c) {
  std::string text;
  bool first = true;
  for (const ast::Assignment& a : args) {
    Value v = a.expr ? eval(*a.expr, c) : Value();
    if (!first) text += ", ";
    first = false;
    if (!a.name.empty()) {
      text += a.name;
      text += " = ";
    }
    v.appendEcho(text);
  }
  log_.echo(text);
}

void Evaluator::doAssert(const ast::AssignmentList& args, const ContextPtr& c,
                         const ast::Location& loc, const char*) {
  const ast::Assignment* cond = nullptr;
  const ast::Assignment* msg = nullptr;
  size_t positional = 0;
  for (const ast::Assignment& a : args) {
    if (a.name.empty()) {
      if (positional == 0)
        cond = &a;
      else if (positional == 1)
        msg = &a;
      ++positional;
    } else if (a.name == "condition") {
      cond = &a;
    } else if (a.name == "message") {
      msg = &a;
    } else if (a.name[0] != '$') {
      log_.warning("variable " + a.name + " not specified as parameter", loc);
    }
  }
  if (positional > 2) log_.warning("Too many unnamed arguments supplied", loc);
  if (!cond || !cond->expr) {
    log_.warning("Ignoring unknown variable 'condition'", loc);
    fail("Assertion failed", loc);
  }
  Value ok = eval(*cond->expr, c);
  if (ok.toBool()) return;
  std::string text = "Assertion '";
  text += printExpr(*cond->expr);
  text += "' failed";
  if (msg && msg->expr) {
    Value m = eval(*msg->expr, c);
    if (!m.isUndef()) {
      text += ": ";
      text += m.toEchoString();
    }
  }
  fail(text, loc);
}

Arguments Evaluator::evalArguments(const ast::AssignmentList& args, const ContextPtr& c) {
  Arguments out;
  out.reserve(args.size());
  stackUnits_ += kBuiltinArgumentUnits;
  UnitsGuard units{stackUnits_, kBuiltinArgumentUnits};
  for (const ast::Assignment& a : args)
    out.push_back(CallArgument{a.name, a.expr ? eval(*a.expr, c) : Value()});
  return out;
}

Value Evaluator::callParentModule(const Arguments& args, const ast::Location& loc) {
  double n = 1;
  if (args.size() > 1) {
    log_.warning("parent_module() number of parameters does not match", loc);
    return Value();
  }
  if (!args.empty()) {
    if (!args[0].value.getDouble(n)) return Value();
  }
  if (n < 0) {
    log_.warning("Negative parent module index (" + formatNumber(n) + ") not allowed", loc);
    return Value();
  }
  size_t size = moduleStack_.size();
  if (n >= double(size)) {
    log_.warning("Parent module index (" + formatNumber(n) +
                     ") greater than the number of modules on the stack",
                 loc);
    return Value();
  }
  return Value(moduleStack_[size - 1 - size_t(n)]);
}

Value Evaluator::evalCall(const ast::Expr& e, const ContextPtr& c) {
  const ast::Expr& callee = *e.operands[0];
  if (callee.kind == ast::ExprKind::Identifier) {
    Sym s = sym(callee);
    if (maybeVariable(s)) {
      if (dollar_[s]) {
        // openscad 2021.01 does not call a function value held in a `$` variable (a `$` name
        // that holds anything else falls through to the function definitions)
        if (lookupVariable(s, *c, callee.loc, true).isFunction()) {
          log_.warning("Can't call function on dynamically scoped variable", e.loc);
          return Value();
        }
      } else if (const Value* var = lookupRef(callee, c.get()); var && var->isFunction()) {
        // the function value stays in its binding for the whole call (bindings are not
        // rebound while an expression that reads them is being evaluated)
        const FunctionValue& f = var->function();
        return callFunction(callee.text, s, f.literal->args, f.literal->operands[0].get(),
                            f.closure, e, c, e.loc);
      }
    }
    ConstContextPtr where;
    DynamicMark mark{dynamic_, dynamic_.size()};
    if (maybeFunction(s))
      if (const ast::FunctionDefinition* def = findFunction(s, *c, where))
        return callFunction(def->name, s, def->params, def->body.get(), where, e, c, def->loc);
    if (s == symParentModule) return callParentModule(evalArguments(e.args, c), e.loc);
    if (s == symIsUndef && e.args.size() == 1 && e.args[0].expr &&
        e.args[0].expr->kind == ast::ExprKind::Identifier) {
      // openscad looks the variable up silently here.
      const ast::Expr& id = *e.args[0].expr;
      return Value(lookupVariable(sym(id), *c, id.loc, true).isUndef());
    }
    if (BuiltinFunction fn = builtin(s)) {
      try {
        stackUnits_ += kBuiltinArgumentUnits;
        UnitsGuard units{stackUnits_, kBuiltinArgumentUnits};
        if (fn == lenFunction_ && e.args.size() == 1 && e.args[0].name.empty() && e.args[0].expr) {
          if (const Value* p = lookupRef(*e.args[0].expr, c.get()))
            if (p->isVector() || p->isString()) return Value(double(p->length()));
          Value v = eval(*e.args[0].expr, c);
          if (v.isVector() || v.isString()) return Value(double(v.length()));
          Arguments args{CallArgument{std::string(), std::move(v)}};
          return fn(args, log_, e.loc);
        }
        Arguments args = takeArguments();
        args.reserve(e.args.size());
        for (const ast::Assignment& a : e.args)
          args.push_back(CallArgument{a.name, a.expr ? eval(*a.expr, c) : Value()});
        Value result = fn(args, log_, e.loc);
        giveBack(args);
        return result;
      } catch (EvalError& err) {
        trace(err, callee.text, e.loc);
        throw;
      }
    }
    log_.warning("Ignoring unknown function '" + callee.text + "'", e.loc);
    return Value();
  }
  Value f = eval(callee, c);
  if (!f.isFunction()) {
    log_.warning(std::string("Can't call function on ") + f.typeName(), e.loc);
    return Value();
  }
  const FunctionValue& fv = f.function();
  return callFunction("function", -1, fv.literal->args, fv.literal->operands[0].get(), fv.closure,
                      e, c, e.loc);
}

void Evaluator::bindParameters(Context& fc, const ast::AssignmentList& params,
                               const ConstContextPtr& defCtx, const ast::AssignmentList& callArgs,
                               const ContextPtr& caller, const ast::Location& callLoc) {
  // Defaults first, evaluated in the definition's context (they do not see other parameters).
  // A literal default of a parameter that the call passes by position cannot print anything,
  // so it is not evaluated at all.
  ContextPtr defMutable = std::const_pointer_cast<Context>(defCtx);
  size_t positionalGiven = 0;
  for (const ast::Assignment& a : callArgs)
    if (a.name.empty()) ++positionalGiven;
  fc.vars.reserve(params.size());
  for (size_t k = 0; k < params.size(); ++k) {
    const ast::Assignment& p = params[k];
    Sym s = sym(p);
    bool skip = k < positionalGiven && p.expr && isConstant(*p.expr);
    fc.add(s, p.expr && !skip ? eval(*p.expr, defMutable) : Value(), isDollar(s));
  }
  // The usual call: positional arguments only, distinct parameter names. Argument k binds
  // parameter k (what the general resolution below does for such calls, warnings included).
  if (positionalGiven == callArgs.size()) {
    size_t bound = std::min(positionalGiven, params.size());
    bool distinct = true;
    for (size_t i = 1; i < bound && distinct; ++i)
      for (size_t j = 0; j < i; ++j)
        if (fc.vars[i].sym == fc.vars[j].sym) distinct = false;
    if (distinct) {
      if (positionalGiven > params.size())
        log_.warning("Too many unnamed arguments supplied", callLoc);
      stackUnits_ += kArgumentUnits;
      UnitsGuard units{stackUnits_, kArgumentUnits};
      for (size_t k = 0; k < bound; ++k) {
        const ast::Assignment& a = callArgs[k];
        Binding& b = fc.vars[k];
        b.value = a.expr ? eval(*a.expr, caller) : Value();
        if (isDollar(b.sym)) fc.hasDollar = true;
      }
      return;
    }
  }
  // Resolve call arguments to parameter names, with openscad's warnings.
  // Resolved (parameter, argument) pairs; a fixed buffer for the usual small calls.
  struct Pairs {
    std::pair<Sym, const ast::Assignment*> small[8];
    std::vector<std::pair<Sym, const ast::Assignment*>> big;
    size_t n = 0;
    std::pair<Sym, const ast::Assignment*>* begin() { return big.empty() ? small : big.data(); }
    std::pair<Sym, const ast::Assignment*>* end() { return begin() + n; }
    void emplace_back(Sym s, const ast::Assignment* a) {
      if (n == 8 && big.empty()) big.assign(small, small + 8);
      if (!big.empty()) {
        big.emplace_back(s, a);
      } else {
        small[n] = {s, a};
      }
      ++n;
    }
  } resolved;
  size_t positional = 0;
  bool tooMany = false;
  for (const ast::Assignment& a : callArgs) {
    if (a.name.empty()) {
      if (positional < params.size()) {
        Sym s = sym(params[positional++]);
        bool found = false;
        for (auto& r : resolved)
          if (r.first == s) {
            r.second = &a;
            found = true;
          }
        if (!found) resolved.emplace_back(s, &a);
      } else if (!tooMany) {
        log_.warning("Too many unnamed arguments supplied", callLoc);
        tooMany = true;
      }
    } else {
      Sym s = sym(a);
      bool found = false;
      for (auto& r : resolved)
        if (r.first == s) {
          r.second = &a;
          found = true;
        }
      if (found) {
        log_.warning("argument " + a.name + " supplied more than once", callLoc);
      } else {
        bool isParam = false;
        for (const ast::Assignment& p : params)
          if (p.name == a.name) isParam = true;
        if (!isParam && !isDollar(s))
          log_.warning("variable " + a.name + " not specified as parameter", callLoc);
        resolved.emplace_back(s, &a);
      }
    }
  }
  stackUnits_ += kArgumentUnits;
  UnitsGuard units{stackUnits_, kArgumentUnits};
  for (const auto& r : resolved) {
    Value v = r.second->expr ? eval(*r.second->expr, caller) : Value();
    fc.set(r.first, std::move(v), isDollar(r.first));
  }
}

Value Evaluator::callFunction(const std::string& fname, Sym self, const ast::AssignmentList& params,
                              const ast::Expr* body, const ConstContextPtr& defCtx,
                              const ast::Expr& callExpr, const ContextPtr& caller,
                              const ast::Location& tailLimitLoc) {
  enterFrame(kFunctionUnits, "function", fname, callExpr.loc);
  UnitsGuard units{stackUnits_, kFunctionUnits};
  try {
    auto fc = makeContext(defCtx);
    bindParameters(*fc, params, defCtx, callExpr.args, caller, callExpr.loc);
    unsigned counter = 0;
    // Like openscad, `$` bindings made by let in one tail iteration stay visible in the next.
    // Contexts on the dynamic stack must outlive their entries there (declared before mark).
    std::vector<ContextPtr> alive;
    DynamicMark mark{dynamic_, dynamic_.size()};
    while (true) {
      if (fc->hasDollar) {
        dynamic_.push_back(fc.get());
        alive.push_back(fc);
      }
      ContextPtr lc = fc;
      const ast::Expr* x = body;
      const ast::Expr* tail = nullptr;
      Value result;
      while (x) {
        using K = ast::ExprKind;
        if (x->kind == K::Ternary) {
          x = x->operands[evalCondition(*x->operands[0], lc) ? 1 : 2].get();
        } else if (x->kind == K::Let) {
          auto next = makeContext(lc);
          assignSequential(x->args, next);
          if (next->hasDollar) alive.push_back(next);
          lc = std::move(next);
          x = x->operands[0].get();
        } else if (x->kind == K::Assert) {
          doAssert(x->args, lc, x->loc, nullptr);
          x = x->operands.empty() ? nullptr : x->operands[0].get();
        } else if (x->kind == K::Echo) {
          doEcho(x->args, lc);
          x = x->operands.empty() ? nullptr : x->operands[0].get();
        } else if (x->kind == K::Call && self >= 0 && x->operands[0]->kind == K::Identifier &&
                   sym(*x->operands[0]) == self) {
          tail = x;
          break;
        } else {
          result = eval(*x, lc);
          break;
        }
      }
      if (!tail) return result;
      auto next = makeContext(defCtx);
      bindParameters(*next, params, defCtx, tail->args, lc, tail->loc);
      fc = std::move(next);
      if (counter++ == kMaxTailCalls)
        fail("Recursion detected calling function '" + fname + "'", tailLimitLoc);
    }
  } catch (EvalError& err) {
    trace(err, fname, callExpr.loc);
    throw;
  }
}

// ---------------------------------------------------------------- instantiation

void Evaluator::evalHoisted(const ScopeTable& t, Context& c) {
  ContextPtr self = c.shared_from_this();
  for (const auto& h : t.assignments) {
    Value v = h.assignment->expr ? eval(*h.assignment->expr, self) : Value();
    c.set(h.sym, std::move(v), h.dollar);
  }
}

void Evaluator::evalScope(const ast::Scope& scope, const ContextPtr& parent,
                          std::vector<NodePtr>& out) {
  if (scope.assignments.empty() && scope.functions.empty() && scope.modules.empty()) {
    for (const auto& inst : scope.children) instantiate(*inst, parent, out);
    return;
  }
  const ScopeTable& t = table(scope);
  auto c = makeContext(parent);
  c->defs = &t;
  c->hasDollar = t.hasDollarAssignment;
  DynamicScope ds(*this, c.get());
  evalHoisted(t, *c);
  for (const auto& inst : scope.children) instantiate(*inst, c, out);
}

std::vector<NodePtr> Evaluator::instantiateChildren(const ast::ModuleInstantiation& inst,
                                                    const ContextPtr& ctx) {
  std::vector<NodePtr> out;
  if (inst.scope) evalScope(*inst.scope, ctx, out);
  return out;
}

namespace {
NodePtr makeNode(const std::string& name, const ast::ModuleInstantiation& inst) {
  auto n = std::make_shared<Node>();
  n->name = name;
  n->loc = inst.loc;
  n->isRoot = inst.isRoot;
  n->isHighlight = inst.isHighlight;
  n->isBackground = inst.isBackground;
  return n;
}
}  // namespace

void Evaluator::instantiate(const ast::ModuleInstantiation& inst, const ContextPtr& c,
                            std::vector<NodePtr>& out) {
  const std::string& n = inst.name;
  try {
    Sym s = sym(n);
    ConstContextPtr where;
    DynamicMark mark{dynamic_, dynamic_.size()};
    if (const ast::ModuleDefinition* def = findModule(s, *c, where)) {
      instantiateUserModule(*def, where, inst, c, out);
      return;
    }
    // Builtin and control instantiations take native stack in openscad too; they count
    // towards the limit that user modules and functions check.
    stackUnits_ += kModuleUnits;
    UnitsGuard units{stackUnits_, kModuleUnits};
    if (n == "if") {
      Value cond = inst.args.empty() || !inst.args[0].expr ? Value() : eval(*inst.args[0].expr, c);
      // openscad's .csg has a group for a taken branch (even empty), nothing for a false
      // condition without else.
      NodePtr node = makeNode("group", inst);
      if (cond.toBool()) {
        if (inst.scope) evalScope(*inst.scope, c, node->children);
      } else if (inst.elseScope) {
        evalScope(*inst.elseScope, c, node->children);
      } else {
        return;
      }
      out.push_back(node);
      return;
    }
    if (n == "for" || n == "intersection_for") {
      instantiateFor(inst, c, out, n == "intersection_for");
      return;
    }
    if (n == "let" || n == "assign") {
      if (n == "assign")
        log_.message(Severity::Deprecated,
                     "The assign() module will be removed in future releases. Use a regular "
                     "assignment instead.",
                     &inst.loc);
      auto lc = makeContext(c);
      DynamicMark mark{dynamic_, dynamic_.size()};
      if (n == "let") {
        assignSequential(inst.args, lc);
      } else {
        for (const ast::Assignment& a : inst.args) {
          Sym as = sym(a);
          lc->set(as, a.expr ? eval(*a.expr, c) : Value(), isDollar(as));
        }
        if (lc->hasDollar) dynamic_.push_back(lc.get());
      }
      NodePtr node = makeNode("group", inst);
      if (inst.scope) evalScope(*inst.scope, lc, node->children);
      out.push_back(node);
      return;
    }
    if (n == "echo" || n == "assert") {
      if (n == "echo")
        doEcho(inst.args, c);
      else
        doAssert(inst.args, c, inst.loc, "assert");
      // A group only when something is inside (as openscad's .csg export shows).
      NodePtr node = makeNode("group", inst);
      if (inst.scope) evalScope(*inst.scope, c, node->children);
      if (!node->children.empty()) out.push_back(node);
      return;
    }
    if (n == "children" || n == "child") {
      instantiateChildrenStatement(inst, c, out);
      return;
    }
    if (BuiltinModule bm = findBuiltinModule(n)) {
      Arguments args = evalArguments(inst.args, c);
      // `$` arguments of a builtin are seen by its children (and its own $fn lookups).
      auto ac = makeContext(c);
      for (const CallArgument& a : args)
        if (!a.name.empty() && a.name[0] == '$') ac->set(intern(a.name), a.value, true);
      DynamicScope ds(*this, ac.get());
      noteRootModifier(*this, inst);  // a builtin's `!` counts before it runs, as in openscad
      NodePtr node = bm(*this, inst, args, ac);
      if (node) {
        node->isRoot = inst.isRoot;
        node->isHighlight = inst.isHighlight;
        node->isBackground = inst.isBackground;
        node->loc = inst.loc;
        out.push_back(node);
      }
      return;
    }
    log_.warning("Ignoring unknown module '" + n + "'", inst.loc);
  } catch (EvalError& err) {
    trace(err, n, inst.loc);
    throw;
  }
}

void Evaluator::instantiateUserModule(const ast::ModuleDefinition& def,
                                      const ConstContextPtr& defCtx,
                                      const ast::ModuleInstantiation& inst, const ContextPtr& c,
                                      std::vector<NodePtr>& out) {
  enterFrame(kModuleUnits, "module", def.name, inst.loc);
  UnitsGuard units{stackUnits_, kModuleUnits};
  moduleStack_.push_back(def.name);
  struct Pop {
    std::vector<std::string>& s;
    ~Pop() { s.pop_back(); }
  } pop{moduleStack_};

  auto mc = makeContext(defCtx);
  mc->instantiation = &inst;
  mc->callerContext = c;
  bindParameters(*mc, def.params, defCtx, inst.args, c, inst.loc);
  size_t nChildren = inst.scope ? inst.scope->children.size() : 0;
  mc->set(symChildren, Value(double(nChildren)), true);
  mc->set(symParentModules, Value(double(moduleStack_.size())), true);
  DynamicScope ds(*this, mc.get());
  NodePtr node = makeNode("group", inst);
  if (def.body) {
    const ScopeTable& t = table(*def.body);
    mc->defs = &t;
    evalHoisted(t, *mc);
    for (const auto& child : def.body->children) instantiate(*child, mc, node->children);
  }
  noteRootModifier(*this, inst);
  out.push_back(node);
}

void Evaluator::instantiateChildrenStatement(const ast::ModuleInstantiation& inst,
                                             const ContextPtr& c, std::vector<NodePtr>& out) {
  if (inst.name == "child" && !childDeprecationShown_++)
    log_.message(Severity::Deprecated,
                 "child() will be removed in future releases. Use children() instead.");
  const Context* mc = findModuleContext(*c);
  if (!mc || !mc->instantiation) return;
  const ast::ModuleInstantiation& caller = *mc->instantiation;
  ContextPtr callerCtx = std::const_pointer_cast<Context>(mc->callerContext);
  const ast::Scope* scope = caller.scope.get();
  size_t count = scope ? scope->children.size() : 0;

  // The children scope's own assignments and definitions, evaluated in the caller's context.
  ContextPtr cc = callerCtx;
  if (scope &&
      (!scope->assignments.empty() || !scope->functions.empty() || !scope->modules.empty())) {
    const ScopeTable& t = table(*scope);
    cc = makeContext(callerCtx);
    cc->defs = &t;
    cc->hasDollar = t.hasDollarAssignment;
    evalHoisted(t, *cc);
  }
  // The children's own `$` assignments sit below the module's context on the dynamic stack
  // (openscad creates that context with the instantiation), so the module's values win.
  struct BelowModule {
    std::vector<const Context*>& stack;
    const Context* inserted = nullptr;
    ~BelowModule() {
      if (!inserted) return;
      for (size_t i = stack.size(); i-- > 0;)
        if (stack[i] == inserted) {
          stack.erase(stack.begin() + long(i));
          break;
        }
    }
  } below{dynamic_};
  if (cc.get() != callerCtx.get() && cc->hasDollar) {
    size_t pos = dynamic_.size();
    for (size_t i = dynamic_.size(); i-- > 0;)
      if (dynamic_[i] == mc) {
        pos = i;
        break;
      }
    dynamic_.insert(dynamic_.begin() + long(pos), cc.get());
    below.inserted = cc.get();
  }
  auto one = [&](double index, std::vector<NodePtr>& into) {
    if (index < 0) {
      log_.warning("Negative children index (" + formatNumber(index) + ") not allowed");
      return;
    }
    if (index >= double(count)) {
      log_.warning("Children index (" + formatNumber(index) + ") out of bounds (" +
                   std::to_string(count) + " children)");
      return;
    }
    instantiate(*scope->children[size_t(index)], cc, into);
  };

  if (inst.args.empty() && inst.name == "child") {
    one(0, out);  // child() is child(0)
    return;
  }
  if (inst.args.empty()) {
    NodePtr node = makeNode("group", inst);
    for (size_t i = 0; i < count; ++i) instantiate(*scope->children[i], cc, node->children);
    out.push_back(node);
    return;
  }
  Value v = inst.args[0].expr ? eval(*inst.args[0].expr, c) : Value();
  double d;
  if (v.getDouble(d)) {
    one(d, out);
    return;
  }
  if (v.isVector() || v.isRange()) {
    NodePtr node = makeNode("group", inst);
    iterate(v, inst.loc, [&](const Value& x) {
      double k;
      if (x.getDouble(k)) {
        one(k, node->children);
      } else {
        log_.warning("Bad parameter type (" + x.toEchoString() +
                         ") for children, only accept: empty, number, vector, range",
                     inst.loc);
      }
    });
    out.push_back(node);
    return;
  }
  log_.warning("Bad parameter type (" + v.toEchoString() +
                   ") for children, only accept: empty, number, vector, range",
               inst.loc);
}

void Evaluator::forLoop(const ast::AssignmentList& args, size_t index, const ContextPtr& c,
                        const ast::Location& loc,
                        const std::function<void(const ContextPtr&)>& body) {
  if (index == args.size()) {
    body(c);
    return;
  }
  const ast::Assignment& a = args[index];
  Value seq = a.expr ? eval(*a.expr, c) : Value();
  Sym s = sym(a);
  bool dollar = isDollar(s);
  iterate(seq, loc, [&](const Value& v) {
    auto lc = makeContext(c);
    lc->add(s, v, dollar);
    DynamicScope ds(*this, lc.get());
    forLoop(args, index + 1, lc, loc, body);
  });
}

void Evaluator::instantiateFor(const ast::ModuleInstantiation& inst, const ContextPtr& c,
                               std::vector<NodePtr>& out, bool intersection) {
  // Both forms collect every iteration's nodes directly (openscad's .csg shows no
  // per-iteration group for intersection_for either).
  NodePtr node = makeNode(intersection ? "intersection" : "group", inst);
  if (inst.args.empty()) {
    out.push_back(node);
    return;
  }
  forLoop(inst.args, 0, c, inst.loc, [&](const ContextPtr& lc) {
    if (!inst.scope) return;
    evalScope(*inst.scope, lc, node->children);
  });
  out.push_back(node);
}

}  // namespace scad
