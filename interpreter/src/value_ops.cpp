// Operators on values with openscad 2021.01's rules and warning texts.
//
// Operations applied element by element inside vectors (vector + vector, scalar * vector,
// unary minus, ...) never warn: an undefined element silently becomes undef, as in openscad.
// Only the top-level operation reports "undefined operation (...)".
#include <cmath>
#include <string>

#include "log.h"
#include "value.h"

namespace scad {

namespace {

void warnUndefined(Log& log, const ast::Location& loc, const Value& a, ast::Op op, const Value& b) {
  std::string text = "undefined operation (";
  text += a.typeName();
  text += ' ';
  text += ast::opSymbol(op);
  text += ' ';
  text += b.typeName();
  text += ')';
  log.warning(text, loc);
}

// --- element-wise helpers (silent) ------------------------------------------------------------

Value addSilent(const Value& a, const Value& b, bool subtract);

Value addVectors(const ValueList& a, const ValueList& b, bool subtract) {
  size_t n = std::min(a.size(), b.size());
  ValueList out;
  out.reserve(n);
  for (size_t i = 0; i < n; ++i) out.push_back(addSilent(a[i], b[i], subtract));
  return Value(std::move(out));
}

Value addSilent(const Value& a, const Value& b, bool subtract) {
  if (a.isNumber() && b.isNumber()) {
    return Value(subtract ? a.toDouble() - b.toDouble() : a.toDouble() + b.toDouble());
  }
  if (a.isVector() && b.isVector()) return addVectors(a.vec(), b.vec(), subtract);
  return Value();
}

Value negateSilent(const Value& v) {
  if (v.isNumber()) return Value(-v.toDouble());
  if (v.isVector()) {
    ValueList out;
    out.reserve(v.vec().size());
    for (const Value& e : v.vec()) out.push_back(negateSilent(e));
    return Value(std::move(out));
  }
  return Value();
}

// s * v (scalarLeft) or v * s, element by element, recursing into nested vectors.
Value scaleVector(const ValueList& v, double s, bool scalarLeft) {
  ValueList out;
  out.reserve(v.size());
  for (const Value& e : v) {
    if (e.isNumber()) {
      out.push_back(Value(scalarLeft ? s * e.toDouble() : e.toDouble() * s));
    } else if (e.isVector()) {
      out.push_back(scaleVector(e.vec(), s, scalarLeft));
    } else {
      out.push_back(Value());
    }
  }
  return Value(std::move(out));
}

// v / s (scalarLeft false) or s / v (true), element by element.
Value divideVector(const ValueList& v, double s, bool scalarLeft) {
  ValueList out;
  out.reserve(v.size());
  for (const Value& e : v) {
    if (e.isNumber()) {
      out.push_back(Value(scalarLeft ? s / e.toDouble() : e.toDouble() / s));
    } else if (e.isVector()) {
      out.push_back(divideVector(e.vec(), s, scalarLeft));
    } else {
      out.push_back(Value());
    }
  }
  return Value(std::move(out));
}

// --- vector multiplication ----------------------------------------------------------------------

std::string vectorEntryError(size_t i) {
  return "Vector must contain only numbers. Problem at index " + std::to_string(i);
}
std::string matrixShapeError(size_t i) {
  return "Matrix must be rectangular. Problem at row " + std::to_string(i);
}
std::string matrixEntryError(size_t i, size_t j) {
  return "Matrix must contain only numbers. Problem at row " + std::to_string(i) + ", col " +
         std::to_string(j);
}

// vector * matrix, once the sizes are known to agree. openscad walks the matrix column by
// column (checking each row's shape on the first column, then the vector's entry, then the
// matrix's), which decides which problem it reports; with no columns nothing is checked.
// It reports a failure once without a location before its caller reports it again with one;
// we do the same.
bool vectorTimesMatrix(const ValueList& v, const ValueList& m, ValueList& out, std::string& error,
                       Log& log) {
  size_t columns = m[0].vec().size();
  out.clear();
  out.reserve(columns);
  for (size_t j = 0; j < columns; ++j) {
    double sum = 0;
    for (size_t i = 0; i < v.size(); ++i) {
      if (j == 0 && (!m[i].isVector() || m[i].vec().size() != columns)) {
        error = matrixShapeError(i);
      } else if (!v[i].isNumber()) {
        error = vectorEntryError(i);
      } else if (!m[i].vec()[j].isNumber()) {
        error = matrixEntryError(i, j);
      } else {
        sum += v[i].toDouble() * m[i].vec()[j].toDouble();
        continue;
      }
      log.warning(error);
      return false;
    }
    out.push_back(Value(sum));
  }
  return true;
}

Value multiplyVectors(const ValueList& a, const ValueList& b, Log& log, const ast::Location& loc) {
  if (a.empty() || b.empty()) {
    log.warning("Multiplication is undefined on empty vectors", loc);
    return Value();
  }
  ValueType firstA = a[0].type(), firstB = b[0].type();
  std::string error;
  if (firstA == ValueType::Number && firstB == ValueType::Number) {
    // dot product
    if (a.size() != b.size()) {
      log.warning("vector*vector requires matching lengths (" + std::to_string(a.size()) +
                      " != " + std::to_string(b.size()) + ")",
                  loc);
      return Value();
    }
    double sum = 0;
    for (size_t i = 0; i < a.size(); ++i) {
      if (!a[i].isNumber() || !b[i].isNumber()) {
        warnUndefined(log, loc, a[i], ast::Op::Multiply, b[i]);
        return Value();
      }
      sum += a[i].toDouble() * b[i].toDouble();
    }
    return Value(sum);
  }
  if (firstA == ValueType::Number && firstB == ValueType::Vector) {
    if (a.size() != b.size()) {
      log.warning("vector*matrix requires vector length to match matrix row count (" +
                      std::to_string(a.size()) + " != " + std::to_string(b.size()) + ")",
                  loc);
      return Value();
    }
    ValueList out;
    if (!vectorTimesMatrix(a, b, out, error, log)) {
      log.warning(error, loc);
      return Value();
    }
    return Value(std::move(out));
  }
  if (firstA == ValueType::Vector && firstB == ValueType::Number) {
    size_t columns = a[0].vec().size();
    if (columns != b.size()) {
      log.warning("matrix*vector requires matrix column count to match vector length (" +
                      std::to_string(columns) + " != " + std::to_string(b.size()) + ")",
                  loc);
      return Value();
    }
    // Row by row: the row's shape, then for each column the matrix entry and the vector's.
    ValueList out;
    out.reserve(a.size());
    for (size_t i = 0; i < a.size(); ++i) {
      if (!a[i].isVector() || a[i].vec().size() != columns) {
        log.warning(matrixShapeError(i), loc);
        return Value();
      }
      const ValueList& row = a[i].vec();
      double sum = 0;
      for (size_t j = 0; j < columns; ++j) {
        if (!row[j].isNumber()) {
          log.warning(matrixEntryError(i, j), loc);
          return Value();
        }
        if (!b[j].isNumber()) {
          log.warning(vectorEntryError(j), loc);
          return Value();
        }
        sum += row[j].toDouble() * b[j].toDouble();
      }
      out.push_back(Value(sum));
    }
    return Value(std::move(out));
  }
  if (firstA == ValueType::Vector && firstB == ValueType::Vector) {
    size_t columns = a[0].vec().size();
    if (columns != b.size()) {
      log.warning(
          "matrix*matrix requires left operand column count to match right operand row count (" +
              std::to_string(columns) + " != " + std::to_string(b.size()) + ")",
          loc);
      return Value();
    }
    ValueList out;
    out.reserve(a.size());
    for (size_t i = 0; i < a.size(); ++i) {
      size_t rowSize = a[i].isVector() ? a[i].vec().size() : 0;
      if (!a[i].isVector() || rowSize != b.size()) {
        log.warning(
            "matrix*matrix left operand row length does not match right operand row count (" +
                std::to_string(rowSize) + " != " + std::to_string(b.size()) + ") at row " +
                std::to_string(i),
            loc);
        return Value();
      }
      ValueList row;
      if (!vectorTimesMatrix(a[i].vec(), b, row, error, log)) {
        log.warning(error + "\n\twhile processing left operand at row " + std::to_string(i), loc);
        return Value();
      }
      out.push_back(Value(std::move(row)));
    }
    return Value(std::move(out));
  }
  log.warning(
      std::string("undefined vector*vector multiplication where first elements are types ") +
          a[0].typeName() + " and " + b[0].typeName(),
      loc);
  return Value();
}

// A one-character string, made afresh: Values count references without atomics, so no payload
// may outlive its evaluation in a cache that another evaluation (on another thread, e.g. the
// viewer's worker) shares with results handed to a different thread.
Value asciiCharacter(char c) { return Value(std::string(1, c)); }

// --- comparison
// -----------------------------------------------------------------------------------

bool rangeLess(const RangeValue& a, const RangeValue& b) {
  if (a.begin != b.begin) return a.begin < b.begin;
  if (a.step != b.step) return a.step < b.step;
  return a.end < b.end;
}

Value compare(ast::Op op, const Value& a, const Value& b, Log& log, const ast::Location& loc) {
  if (a.type() != b.type()) {
    warnUndefined(log, loc, a, op, b);
    return Value();
  }
  switch (a.type()) {
    case ValueType::Number:
    case ValueType::Bool: {
      double x = a.toDouble(), y = b.toDouble();
      switch (op) {
        case ast::Op::Less:
          return Value(x < y);
        case ast::Op::LessEqual:
          return Value(x <= y);
        case ast::Op::Greater:
          return Value(x > y);
        default:
          return Value(x >= y);
      }
    }
    case ValueType::String: {
      int c = a.str().compare(b.str());
      switch (op) {
        case ast::Op::Less:
          return Value(c < 0);
        case ast::Op::LessEqual:
          return Value(c <= 0);
        case ast::Op::Greater:
          return Value(c > 0);
        default:
          return Value(c >= 0);
      }
    }
    case ValueType::Vector:
    case ValueType::Range: {
      // openscad derives every vector comparison from `<`: a > b is b < a, a <= b is
      // !(b < a), a >= b is !(a < b) (visible in the types its warnings name).
      bool swap = op == ast::Op::Greater || op == ast::Op::LessEqual;
      bool negate = op == ast::Op::LessEqual || op == ast::Op::GreaterEqual;
      std::string error;
      Value r = swap ? lessThan(b, a, error) : lessThan(a, b, error);
      if (r.isUndef()) {
        log.warning(error, loc);
        return r;
      }
      return Value(negate ? !r.toBool() : r.toBool());
    }
    default: {
      std::string text = "operation undefined (";
      text += a.typeName();
      text += ' ';
      text += ast::opSymbol(op);
      text += ' ';
      text += b.typeName();
      text += ')';
      log.warning(text, loc);
      return Value();
    }
  }
}

}  // namespace

Value lessThan(const Value& a, const Value& b, std::string& error) {
  if (a.type() != b.type()) {
    error = std::string("undefined operation (") + a.typeName() + " < " + b.typeName() + ")";
    return Value();
  }
  switch (a.type()) {
    case ValueType::Number:
    case ValueType::Bool:
      return Value(a.toDouble() < b.toDouble());
    case ValueType::String:
      return Value(a.str() < b.str());
    case ValueType::Range:
      return Value(rangeLess(a.range(), b.range()));
    case ValueType::Vector: {
      const ValueList& x = a.vec();
      const ValueList& y = b.vec();
      size_t n = std::min(x.size(), y.size());
      for (size_t i = 0; i < n; ++i) {
        for (int pass = 0; pass < 2; ++pass) {
          Value r = pass == 0 ? lessThan(x[i], y[i], error) : lessThan(y[i], x[i], error);
          if (r.isUndef()) {
            error += "\n\tin vector comparison at index " + std::to_string(i);
            return r;
          }
          if (r.toBool()) return Value(pass == 0);
        }
      }
      return Value(x.size() < y.size());
    }
    default:
      error = std::string("operation undefined (") + a.typeName() + " < " + b.typeName() + ")";
      return Value();
  }
}

Value unaryOp(ast::Op op, const Value& v, Log& log, const ast::Location& loc) {
  switch (op) {
    case ast::Op::Not:
      return Value(!v.toBool());
    case ast::Op::Plus:
      return v;
    case ast::Op::Negate:
      if (v.isNumber()) return Value(-v.toDouble());
      if (v.isVector()) return negateSilent(v);
      log.warning(std::string("undefined operation (-") + v.typeName() + ")", loc);
      return Value();
    default:
      return Value();
  }
}

Value binaryOp(ast::Op op, const Value& a, const Value& b, Log& log, const ast::Location& loc) {
  switch (op) {
    case ast::Op::Equal:
      return Value(a == b);
    case ast::Op::NotEqual:
      return Value(!(a == b));
    case ast::Op::Less:
    case ast::Op::LessEqual:
    case ast::Op::Greater:
    case ast::Op::GreaterEqual:
      if (a.isNumber() && b.isNumber()) {
        double x = a.toDouble(), y = b.toDouble();
        if (op == ast::Op::Less) return Value(x < y);
        if (op == ast::Op::LessEqual) return Value(x <= y);
        if (op == ast::Op::Greater) return Value(x > y);
        return Value(x >= y);
      }
      return compare(op, a, b, log, loc);
    case ast::Op::And:
      // The evaluator short-circuits; this is the non-short-circuit meaning.
      return Value(a.toBool() && b.toBool());
    case ast::Op::Or:
      return Value(a.toBool() || b.toBool());
    case ast::Op::Add:
    case ast::Op::Subtract: {
      bool subtract = op == ast::Op::Subtract;
      if (a.isNumber() && b.isNumber()) {
        return Value(subtract ? a.toDouble() - b.toDouble() : a.toDouble() + b.toDouble());
      }
      if (a.isVector() && b.isVector()) return addVectors(a.vec(), b.vec(), subtract);
      break;
    }
    case ast::Op::Multiply:
      if (a.isNumber()) {
        if (b.isNumber()) return Value(a.toDouble() * b.toDouble());
        if (b.isVector()) return scaleVector(b.vec(), a.toDouble(), true);
      } else if (a.isVector()) {
        if (b.isNumber()) return scaleVector(a.vec(), b.toDouble(), false);
        if (b.isVector()) return multiplyVectors(a.vec(), b.vec(), log, loc);
      }
      break;
    case ast::Op::Divide:
      if (a.isNumber()) {
        if (b.isNumber()) return Value(a.toDouble() / b.toDouble());
        if (b.isVector()) return divideVector(b.vec(), a.toDouble(), true);
      } else if (a.isVector() && b.isNumber()) {
        return divideVector(a.vec(), b.toDouble(), false);
      }
      break;
    case ast::Op::Modulo:
      if (a.isNumber() && b.isNumber()) return Value(std::fmod(a.toDouble(), b.toDouble()));
      break;
    case ast::Op::Power:
      if (a.isNumber() && b.isNumber()) return Value(std::pow(a.toDouble(), b.toDouble()));
      break;
    default:
      return Value();
  }
  warnUndefined(log, loc, a, op, b);
  return Value();
}

Value indexOp(const Value& v, const Value& index, Log& /*log*/, const ast::Location& /*loc*/) {
  if (!index.isNumber()) return Value();
  double d = index.toDouble();
  // openscad truncates toward zero, so -0.5 selects element 0; nan and -1 or less select none.
  if (!(d > -1)) return Value();
  if (d >= 18446744073709551616.0) return Value();
  uint64_t i = static_cast<uint64_t>(d);
  switch (v.type()) {
    case ValueType::Vector: {
      const ValueList& list = v.vec();
      if (i >= list.size()) return Value();
      return list[i];
    }
    case ValueType::String: {
      const std::string& s = v.str();
      if (v.isAscii()) {
        if (i >= s.size()) return Value();
        return asciiCharacter(s[i]);
      }
      if (i >= v.length()) return Value();
      size_t begin = utf8Offset(s, i);
      size_t len = utf8CharLength(static_cast<unsigned char>(s[begin]));
      return Value(s.substr(begin, len));
    }
    case ValueType::Range: {
      // openscad indexes a range's parameters, not its values: [0:2:10][2] is 10.
      const RangeValue& r = v.range();
      if (i == 0) return Value(r.begin);
      if (i == 1) return Value(r.step);
      if (i == 2) return Value(r.end);
      return Value();
    }
    default:
      return Value();
  }
}

Value memberOp(const Value& v, const std::string& member) {
  if (!v.isVector() || member.size() != 1) return Value();
  size_t i;
  switch (member[0]) {
    case 'x':
      i = 0;
      break;
    case 'y':
      i = 1;
      break;
    case 'z':
      i = 2;
      break;
    default:
      return Value();
  }
  const ValueList& list = v.vec();
  return i < list.size() ? list[i] : Value();
}

}  // namespace scad
