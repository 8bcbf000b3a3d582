// Degree trigonometry, exact at multiples of 30 and 45 degrees as openscad's is: the angle is
// reduced to [0, 90] first, so sin(30) is exactly 0.5 and cos(90) exactly 0.
#include <cmath>

#include "value.h"

namespace scad {

namespace {

constexpr double kDegToRad = M_PI / 180.0;
const double kSqrt3 = std::sqrt(3.0);
const double kHalfSqrt3 = kSqrt3 / 2;

// sin of an angle in [0, 90].
double sinFirstQuadrant(double x) {
  if (x == 30) return 0.5;
  if (x == 45) return M_SQRT1_2;
  if (x == 60) return kHalfSqrt3;
  if (x == 90) return 1;
  if (x < 45) return std::sin(x * kDegToRad);
  return std::cos((90 - x) * kDegToRad);
}

// Reduces an angle to [0, 360) the way openscad 2021.01 does: x - 360 * floor(x / 360),
// which is inexact for huge angles (sin(1e17) is sin(288)); beyond |x / 360| >= 2^52 the
// result is nan. -0 stays -0.
bool reduceDegrees(double& x) {
  if (!std::isfinite(x)) return false;
  if (x < 0 || x >= 360) {
    double q = x / 360;
    if (std::fabs(q) >= 4503599627370496.0) return false;
    x = x - 360 * std::floor(q);
  }
  return true;
}

}  // namespace

double sin_degrees(double x) {
  if (!reduceDegrees(x)) return std::nan("");
  bool negative = false;
  if (x >= 180) {
    x -= 180;
    negative = true;
  }
  if (x > 90) x = 180 - x;
  double r = sinFirstQuadrant(x);
  return negative ? -r : r;
}

double cos_degrees(double x) {
  if (!reduceDegrees(x)) return std::nan("");
  bool negative = false;
  if (x >= 180) {
    x -= 180;
    negative = true;
  }
  if (x > 90) {
    x = 180 - x;
    negative = !negative;
  }
  double r = sinFirstQuadrant(90 - x);
  return negative ? -r : r;
}

double tan_degrees(double x) {
  // openscad reduces to [0, 360) first, which decides the signs at the poles and zeros:
  // tan(90) = inf, tan(270) = tan(-90) = -inf, tan(180) = -0.
  if (!reduceDegrees(x)) return std::nan("");
  if (x == 90) return INFINITY;
  if (x == 270) return -INFINITY;
  if (x == 180) return -0.0;
  if (x >= 180) x -= 180;
  bool negative = false;
  if (x > 90) {
    x = 180 - x;
    negative = true;
  }
  double r;
  if (x == 0) {
    r = 0;
  } else if (x == 45) {
    r = 1;
  } else if (x == 60) {
    r = kSqrt3;
  } else {
    r = std::tan(x * kDegToRad);
  }
  return negative ? -r : r;
}

}  // namespace scad
