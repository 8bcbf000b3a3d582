// Number formatting as openscad 2021.01 prints numbers: 6 significant digits through
// double-conversion's precision mode, trailing zeros dropped, exponent form beyond 1e6 and
// below 1e-5, a unique zero, "inf", "-inf" and "nan".
#include <double-conversion/double-conversion.h>

#include <cmath>

#include "value.h"

namespace scad {

namespace {

const double_conversion::DoubleToStringConverter& converter() {
  using C = double_conversion::DoubleToStringConverter;
  static const C c(C::UNIQUE_ZERO | C::EMIT_POSITIVE_EXPONENT_SIGN | C::NO_TRAILING_ZERO, "inf",
                   "nan", 'e', -6, 21, /*max_leading_padding_zeroes_in_precision_mode=*/5,
                   /*max_trailing_padding_zeroes_in_precision_mode=*/0);
  return c;
}

// Integers below 1e6 print as themselves; they are by far the most common numbers in echo
// and str(), so they skip the digit generation.
bool appendSmallInteger(std::string& out, double d) {
  if (!(d > -1e6 && d < 1e6)) return false;
  int i = static_cast<int>(d);
  if (static_cast<double>(i) != d) return false;
  char buf[16];
  char* p = buf + sizeof buf;
  unsigned u = i < 0 ? static_cast<unsigned>(-i) : static_cast<unsigned>(i);
  do {
    *--p = static_cast<char>('0' + u % 10);
    u /= 10;
  } while (u != 0);
  if (i < 0) *--p = '-';
  out.append(p, buf + sizeof buf - p);
  return true;
}

}  // namespace

void appendNumber(std::string& out, double d) {
  if (appendSmallInteger(out, d)) return;
  char buf[64];
  double_conversion::StringBuilder builder(buf, sizeof buf);
  converter().ToPrecision(d, 6, &builder);
  int n = builder.position();
  builder.Finalize();
  out.append(buf, n);
}

std::string formatNumber(double d) {
  std::string out;
  appendNumber(out, d);
  return out;
}

}  // namespace scad
