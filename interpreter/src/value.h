// Values of the OpenSCAD language and their operations, with OpenSCAD 2021.01's rules.
//
// A Value is 16 bytes: a tag and either a double or a pointer to a reference-counted payload.
// Strings, vectors and ranges are immutable and shared: copying a Value never copies the
// elements, which is what makes list-heavy programs fast.
#pragma once

#include <cstdint>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "grammar/grammar.h"
#include "pool.h"

namespace scad {

class Value;
/// A list's elements. Their buffer comes from the evaluator's pool (pool.h): programs build
/// and drop many small lists.
using ValueList = std::vector<Value, pool::Allocator<Value>>;

/// Shared ownership with plain (not atomic) reference counts, for the evaluator's values and
/// contexts: they are made, copied and dropped by one evaluation thread. An evaluation's
/// results may be handed to another thread after it finished (thread join), never shared
/// between threads that run at the same time.
template <typename T>
using LocalPtr = std::__shared_ptr<T, __gnu_cxx::_S_single>;
/// A LocalPtr to a new T, allocated from the evaluation thread's pool (pool.h).
template <typename T, typename... Args>
LocalPtr<T> makeLocal(Args&&... args) {
  return std::__allocate_shared<T, __gnu_cxx::_S_single>(pool::Allocator<T>(),
                                                         std::forward<Args>(args)...);
}
class Log;
class Context;  // the evaluator's lexical environment (see evaluator); closures hold one

struct RangeValue {
  double begin = 0, step = 1, end = 0;
  /// Number of values the range yields, as openscad 2021.01 counts them: 0 when empty (wrong
  /// sign of step) or when a bound or the step is nan; 1 when begin == end or the step is
  /// infinite; UINT32_MAX (4294967295, what openscad reports) when the step is 0 or a bound is
  /// infinite; otherwise floor((end-begin)/step) + 1, the quotient nudged up by one ulp so
  /// [0:0.1:0.3] has 4 values. Counts above UINT32_MAX are returned as-is; the caller applies
  /// OpenSCAD's loop limits.
  uint64_t numValues() const;
  /// The i-th value (the first is `begin` even when the step is infinite).
  double at(uint64_t i) const { return i == 0 ? begin : begin + step * double(i); }
};

/// A function value: a function literal, together with the context it was created in.
struct FunctionValue {
  std::shared_ptr<const ast::Expr> literal;  // kind == FunctionLiteral
  LocalPtr<const Context> closure;
};

enum class ValueType { Undef, Bool, Number, String, Vector, Range, Function };

namespace detail {
/// The reference count at the head of every Value payload (see Value).
struct Counted {
  uint64_t refs = 1;
};
template <typename T>
struct Holder : Counted {
  template <typename... Args>
  explicit Holder(Args&&... args) : obj(std::forward<Args>(args)...) {}
  T obj;
};
}  // namespace detail

class Value {
 public:
  Value() = default;  // undef
  // Copying shares the payload. (Written out so that copying or destroying a number or bool,
  // the common case, is an inline test and no call.)
  Value(const Value& o) : type_(o.type_), owns_(o.owns_), bits_(o.bits_) {
    if (owns_) ++bits_.payload->refs;
  }
  Value(Value&& o) noexcept : type_(o.type_), owns_(o.owns_), bits_(o.bits_) {
    if (o.owns_) {
      o.owns_ = false;
      o.type_ = ValueType::Undef;
    }
  }
  // Both assignments read the source before releasing the old payload: `o` may live inside
  // it (v = v.vec()[0]).
  __attribute__((always_inline)) Value& operator=(const Value& o) {
    ValueType t = o.type_;
    bool owns = o.owns_;
    Bits bits = o.bits_;
    if (owns) ++bits.payload->refs;
    if (owns_ && --bits_.payload->refs == 0) destroyPayload();
    type_ = t;
    owns_ = owns;
    bits_ = bits;
    return *this;
  }
  __attribute__((always_inline)) Value& operator=(Value&& o) noexcept {
    if (this == &o) return *this;
    ValueType t = o.type_;
    bool owns = o.owns_;
    Bits bits = o.bits_;
    o.owns_ = false;
    o.type_ = ValueType::Undef;
    if (owns_ && --bits_.payload->refs == 0) destroyPayload();
    type_ = t;
    owns_ = owns;
    bits_ = bits;
    return *this;
  }
  __attribute__((always_inline)) ~Value() {
    if (owns_ && --bits_.payload->refs == 0) destroyPayload();
  }
  static Value undef() { return Value(); }
  Value(bool b) : type_(ValueType::Bool) { bits_.num = b ? 1 : 0; }
  Value(double d) : type_(ValueType::Number) { bits_.num = d; }
  Value(int i) : type_(ValueType::Number) { bits_.num = i; }
  Value(std::string s);
  Value(const char* s) : Value(std::string(s)) {}
  Value(ValueList v);
  Value(std::shared_ptr<const ValueList> v);
  Value(RangeValue r);
  Value(FunctionValue f);

  ValueType type() const { return type_; }
  bool isUndef() const { return type_ == ValueType::Undef; }
  bool isBool() const { return type_ == ValueType::Bool; }
  bool isNumber() const { return type_ == ValueType::Number; }
  bool isString() const { return type_ == ValueType::String; }
  bool isVector() const { return type_ == ValueType::Vector; }
  bool isRange() const { return type_ == ValueType::Range; }
  bool isFunction() const { return type_ == ValueType::Function; }

  /// OpenSCAD truthiness: false for 0, "", [], undef and false; nan, ranges and functions are
  /// true (as 2021.01).
  bool toBool() const {
    if (type_ == ValueType::Bool || type_ == ValueType::Number) return bits_.num != 0;
    return toBoolOther();
  }
  /// Only meaningful for Number and Bool.
  double toDouble() const {
    return type_ == ValueType::Number || type_ == ValueType::Bool ? bits_.num : 0.0;
  }
  /// True and sets `out` when this is a number (finite, infinite or nan; not a bool), as
  /// openscad's getDouble.
  bool getDouble(double& out) const;
  const std::string& str() const;  // precondition: isString()
  const ValueList& vec() const {   // precondition: isVector() (else an empty list)
    if (type_ == ValueType::Vector && owns_) return held<ValueList>();
    return emptyList();
  }
  static const ValueList& emptyList();
  /// The shared element list. The returned pointer keeps the list alive; it is for callers
  /// outside the evaluation thread's hot paths (it allocates). Evaluator code keeps a Value
  /// copy and uses vec() instead.
  std::shared_ptr<const ValueList> vecPtr() const;
  const RangeValue& range() const;  // precondition: isRange()
  const FunctionValue& function() const;

  /// Name of the type as openscad prints it in warnings: "undefined", "bool", "number",
  /// "string", "vector", "range", "function".
  const char* typeName() const;

  /// Text as `echo` prints it: strings quoted and escaped, numbers via formatNumber,
  /// vectors "[1, 2]", ranges "[0 : 1 : 10]", "undef", "true", functions as their literal.
  std::string toEchoString() const;
  /// Text as `str()` prints it: like toEchoString but strings are not quoted.
  std::string toString() const;

  /// Number of code points for strings, elements for vectors; 0 otherwise.
  size_t length() const;
  /// True when the string is pure ASCII (then code point i is byte i). Precondition: isString().
  bool isAscii() const;

  /// Appends toEchoString() / toString() to `out` (no temporaries for nested vectors).
  void appendEcho(std::string& out) const;
  void appendString(std::string& out) const;

  bool operator==(const Value& o) const;  // OpenSCAD ==
  bool operator!=(const Value& o) const { return !(*this == o); }

 private:
  bool toBoolOther() const;
  // The payload (strings, non-empty vectors, ranges, functions) is one pool block: a reference
  // count followed by the object, whose type the Value's type tells. A Value is 16 bytes, so
  // lists are compact and copies cheap; numbers and bools keep their double in the same place.
  template <typename T>
  const T& held() const {
    return static_cast<const detail::Holder<T>*>(bits_.payload)->obj;
  }
  template <typename T, typename... Args>
  void hold(Args&&... args) {
    using H = detail::Holder<T>;
    void* block = pool::allocate(sizeof(H));
    bits_.payload = new (block) H(std::forward<Args>(args)...);
    owns_ = true;
  }
  void destroyPayload();
  const void* identity() const { return owns_ ? bits_.payload : nullptr; }

  ValueType type_ = ValueType::Undef;
  bool owns_ = false;
  union Bits {
    double num;
    detail::Counted* payload;
  } bits_{0.0};
};

/// OpenSCAD number formatting (double-conversion, 6 significant digits, "-0" printed as "0",
/// "inf", "-inf", "nan").
std::string formatNumber(double d);
/// formatNumber appended to `out`.
void appendNumber(std::string& out, double d);

/// Comparison helper used by vectors: `a < b` with openscad's rules. Returns undef and sets
/// `error` to the warning text when undefined (the caller logs it with a location).
Value lessThan(const Value& a, const Value& b, std::string& error);

/// Operators. Each returns undef for combinations OpenSCAD leaves undefined; when openscad
/// 2021.01 prints "WARNING: undefined operation (<type> <op> <type>)" for the combination,
/// they report it through `log` at `loc`.
Value unaryOp(ast::Op op, const Value& v, Log& log, const ast::Location& loc);
Value binaryOp(ast::Op op, const Value& a, const Value& b, Log& log, const ast::Location& loc);
/// v[i]: vector and string indexing (index truncated toward zero, so -0.5 is 0), undef out
/// of range or for a non-number index; a range's [0], [1], [2] are its begin, step and end
/// (openscad 2021.01). Never warns.
Value indexOp(const Value& v, const Value& index, Log& log, const ast::Location& loc);
/// v.x / v.y / v.z
Value memberOp(const Value& v, const std::string& member);

/// Degree trigonometry exact at multiples of 30 and 45 degrees, as OpenSCAD's.
double sin_degrees(double x);
double cos_degrees(double x);
double tan_degrees(double x);

/// UTF-8 helpers for code-point indexing. Like openscad (glib), a character's byte length is
/// read from its lead byte alone, and a last character cut short by the end of the string
/// does not count: len("ab\xC3") is 2, len("\xC3(") is 1.
size_t utf8CharLength(unsigned char lead);
size_t utf8Length(const std::string& s);
/// Byte offset of code point `index` (s.size() when past the end).
size_t utf8Offset(const std::string& s, size_t index);
/// True when `s` is well-formed UTF-8.
bool utf8Valid(const std::string& s);
/// Appends the UTF-8 encoding of code point `cp` (precondition: valid scalar value).
void appendUtf8(std::string& out, uint32_t cp);

/// OpenSCAD's printing of an expression (used for function values and assert messages),
/// e.g. "function(x, y = 2) ((f(x) % 3) == 1)".
std::string printExpr(const ast::Expr& e);

/// Appends `s` as a double-quoted literal with \" \\ \n \t \r escaped, as openscad prints
/// string literals in expressions and in the .csg dump.
void appendQuotedString(std::string& out, const std::string& s);

}  // namespace scad
