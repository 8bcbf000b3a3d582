// Value: construction, truthiness, equality and printing, with openscad 2021.01's rules.
#include "value.h"

#include <cmath>
#include <cstring>
#include <limits>

namespace scad {

namespace {

// A string payload remembers whether it is pure ASCII, so indexing and len() of the common
// case are O(1) instead of a UTF-8 walk.
struct StringPayload {
  std::string text;
  size_t codePoints = 0;
  bool ascii = true;
  explicit StringPayload(std::string s) : text(std::move(s)) {
    // Eight bytes at a time: strings built by repeated str() make this scan quadratic.
    const char* p = text.data();
    size_t n = text.size(), i = 0;
    uint64_t any = 0;
    for (; i + 8 <= n; i += 8) {
      uint64_t w;
      std::memcpy(&w, p + i, 8);
      any |= w;
    }
    for (; i < n; ++i) any |= static_cast<unsigned char>(p[i]);
    ascii = (any & 0x8080808080808080ULL) == 0;
    codePoints = ascii ? text.size() : utf8Length(text);
  }
};

const std::string& emptyString() {
  static const std::string empty;
  return empty;
}

}  // namespace

const ValueList& Value::emptyList() {
  static const ValueList empty;
  return empty;
}

// ---------------------------------------------------------------------------------------------
// UTF-8

size_t utf8CharLength(unsigned char lead) {
  if (lead < 0xC0) return 1;  // ASCII, or a stray continuation byte
  if (lead < 0xE0) return 2;
  if (lead < 0xF0) return 3;
  if (lead < 0xF8) return 4;
  if (lead < 0xFC) return 5;
  if (lead < 0xFE) return 6;
  return 1;
}

size_t utf8Length(const std::string& s) {
  size_t n = 0;
  for (size_t i = 0; i < s.size();) {
    size_t len = utf8CharLength(static_cast<unsigned char>(s[i]));
    if (i + len > s.size()) break;
    i += len;
    ++n;
  }
  return n;
}

size_t utf8Offset(const std::string& s, size_t index) {
  size_t i = 0;
  for (size_t n = 0; n < index && i < s.size(); ++n) {
    i += utf8CharLength(static_cast<unsigned char>(s[i]));
  }
  return std::min(i, s.size());
}

bool utf8Valid(const std::string& s) {
  for (size_t i = 0; i < s.size();) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    size_t len = c < 0x80 ? 1 : c < 0xC2 ? 0 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : c < 0xF5 ? 4 : 0;
    if (len == 0 || i + len > s.size()) return false;
    uint32_t cp = len == 1 ? c : (c & (0x7F >> len));
    for (size_t k = 1; k < len; ++k) {
      unsigned char d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (d & 0x3F);
    }
    static const uint32_t minimum[5] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < minimum[len] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += len;
  }
  return true;
}

void appendUtf8(std::string& out, uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// ---------------------------------------------------------------------------------------------
// Ranges

uint64_t RangeValue::numValues() const {
  if (std::isnan(begin) || std::isnan(step) || std::isnan(end)) return 0;
  if (step < 0 ? begin < end : begin > end) return 0;
  if (begin == end || std::isinf(step)) return 1;
  const uint64_t uint32Max = std::numeric_limits<uint32_t>::max();
  if (std::isinf(begin) || std::isinf(end) || step == 0) return uint32Max;
  // A quotient just below a whole number (0.3 / 0.1 = 2.9999999999999996) counts as that
  // number, as in openscad.
  double steps =
      std::floor(std::nextafter((end - begin) / step, std::numeric_limits<double>::infinity()));
  if (steps >= 1.8e19) return std::numeric_limits<uint64_t>::max();
  return static_cast<uint64_t>(steps) + 1;
}

// ---------------------------------------------------------------------------------------------
// Construction and access

Value::Value(std::string s) : type_(ValueType::String) { hold<StringPayload>(std::move(s)); }

Value::Value(ValueList v) : type_(ValueType::Vector) {
  if (!v.empty()) hold<ValueList>(std::move(v));
}

Value::Value(std::shared_ptr<const ValueList> v) : type_(ValueType::Vector) {
  // Values count references without atomics: the list is copied.
  if (v && !v->empty()) hold<ValueList>(*v);
}

Value::Value(RangeValue r) : type_(ValueType::Range) { hold<RangeValue>(r); }

Value::Value(FunctionValue f) : type_(ValueType::Function) { hold<FunctionValue>(std::move(f)); }

namespace {
template <typename T>
void destroyHeld(detail::Counted* c) {
  auto* h = static_cast<detail::Holder<T>*>(c);
  h->~Holder<T>();
  pool::release(h, sizeof(detail::Holder<T>));
}
}  // namespace

void Value::destroyPayload() {
  detail::Counted* c = bits_.payload;
  owns_ = false;
  switch (type_) {
    case ValueType::String:
      destroyHeld<StringPayload>(c);
      return;
    case ValueType::Vector:
      destroyHeld<ValueList>(c);
      return;
    case ValueType::Range:
      destroyHeld<RangeValue>(c);
      return;
    case ValueType::Function:
      destroyHeld<FunctionValue>(c);
      return;
    default:
      return;
  }
}

const std::string& Value::str() const {
  if (type_ != ValueType::String) return emptyString();
  return held<StringPayload>().text;
}

bool Value::isAscii() const {
  if (type_ != ValueType::String) return true;
  return held<StringPayload>().ascii;
}

std::shared_ptr<const ValueList> Value::vecPtr() const {
  if (type_ != ValueType::Vector || !owns_)
    return std::shared_ptr<const ValueList>(std::shared_ptr<const ValueList>(), &emptyList());
  Value keep = *this;
  return std::shared_ptr<const ValueList>(&held<ValueList>(),
                                          [keep](const ValueList*) mutable { keep = Value(); });
}

const RangeValue& Value::range() const {
  static const RangeValue none{};
  if (type_ != ValueType::Range) return none;
  return held<RangeValue>();
}

const FunctionValue& Value::function() const {
  static const FunctionValue none{};
  if (type_ != ValueType::Function) return none;
  return held<FunctionValue>();
}

bool Value::getDouble(double& out) const {
  if (type_ != ValueType::Number) return false;
  out = bits_.num;
  return true;
}

bool Value::toBoolOther() const {
  switch (type_) {
    case ValueType::Undef:
      return false;
    case ValueType::Bool:
    case ValueType::Number:
      return bits_.num != 0;  // nan is true, as in openscad
    case ValueType::String:
      return !str().empty();
    case ValueType::Vector:
      return !vec().empty();
    case ValueType::Range:
    case ValueType::Function:
      return true;
  }
  return false;
}

const char* Value::typeName() const {
  switch (type_) {
    case ValueType::Undef:
      return "undefined";
    case ValueType::Bool:
      return "bool";
    case ValueType::Number:
      return "number";
    case ValueType::String:
      return "string";
    case ValueType::Vector:
      return "vector";
    case ValueType::Range:
      return "range";
    case ValueType::Function:
      return "function";
  }
  return "undefined";
}

size_t Value::length() const {
  if (type_ == ValueType::String) return held<StringPayload>().codePoints;
  if (type_ == ValueType::Vector) return vec().size();
  return 0;
}

// ---------------------------------------------------------------------------------------------
// Printing

void Value::appendEcho(std::string& out) const {
  switch (type_) {
    case ValueType::Undef:
      out += "undef";
      return;
    case ValueType::Bool:
      out += bits_.num != 0 ? "true" : "false";
      return;
    case ValueType::Number:
      appendNumber(out, bits_.num);
      return;
    case ValueType::String:
      // openscad quotes strings but does not escape their content.
      out += '"';
      out += str();
      out += '"';
      return;
    case ValueType::Vector: {
      out += '[';
      bool first = true;
      for (const Value& e : vec()) {
        if (!first) out += ", ";
        first = false;
        e.appendEcho(out);
      }
      out += ']';
      return;
    }
    case ValueType::Range: {
      const RangeValue& r = range();
      out += '[';
      appendNumber(out, r.begin);
      out += " : ";
      appendNumber(out, r.step);
      out += " : ";
      appendNumber(out, r.end);
      out += ']';
      return;
    }
    case ValueType::Function: {
      const FunctionValue& f = function();
      if (f.literal) out += printExpr(*f.literal);
      return;
    }
  }
}

void Value::appendString(std::string& out) const {
  if (type_ == ValueType::String) {
    out += str();
  } else {
    appendEcho(out);
  }
}

std::string Value::toEchoString() const {
  std::string out;
  appendEcho(out);
  return out;
}

std::string Value::toString() const {
  if (type_ == ValueType::String) return str();
  std::string out;
  appendEcho(out);
  return out;
}

// ---------------------------------------------------------------------------------------------
// Equality

bool Value::operator==(const Value& o) const {
  if (type_ != o.type_) return false;
  switch (type_) {
    case ValueType::Undef:
      return true;
    case ValueType::Bool:
    case ValueType::Number:
      return bits_.num == o.bits_.num;
    case ValueType::String:
      return identity() == o.identity() || str() == o.str();
    case ValueType::Vector: {
      const ValueList& a = vec();
      const ValueList& b = o.vec();
      if (a.size() != b.size()) return false;
      for (size_t i = 0; i < a.size(); ++i) {
        if (!(a[i] == b[i])) return false;
      }
      return true;
    }
    case ValueType::Range: {
      const RangeValue& a = range();
      const RangeValue& b = o.range();
      return a.begin == b.begin && a.step == b.step && a.end == b.end;
    }
    case ValueType::Function:
      // The same function value (an alias of one literal evaluation) is equal to itself;
      // two evaluations of a literal are different functions.
      return identity() == o.identity();
  }
  return false;
}

}  // namespace scad
