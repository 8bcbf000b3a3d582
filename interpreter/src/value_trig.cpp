// Degree trigonometry, exact at multiples of 30 and 45 degrees as openscad's is: the angle is
// reduced to [0, 90] first, so sin(30) is exactly 0.5 and cos(90) exactly 0.
#include <cmath>

#include "value.h"

namespace scad {

namespace {

constexpr double kDegToRad = M_PI / 180.0;

// sin of an angle in [0, 90].
double sinFirstQuadrant(double x) {
  if (x == 0) return 0;
  if (x == 30) return 0.5;
  if (x == 45) return M_SQRT1_2;
  if (x == 90) return 1;
  if (x < 45) return std::sin(x * kDegToRad);
  return std::cos((90 - x) * kDegToRad);
}

}  // namespace

double sin_degrees(double x) {
  if (!std::isfinite(x)) return std::nan("");
  x = std::fmod(x, 360);
  if (x < 0) x += 360;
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
  if (!std::isfinite(x)) return std::nan("");
  x = std::fmod(x, 360);
  if (x < 0) x += 360;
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
  if (!std::isfinite(x)) return std::nan("");
  x = std::fmod(x, 180);
  if (x < 0) x += 180;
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
  } else if (x == 90) {
    r = INFINITY;
  } else {
    r = std::tan(x * kDegToRad);
  }
  return negative ? -r : r;
}

}  // namespace scad
