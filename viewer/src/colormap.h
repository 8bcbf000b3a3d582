// The heat-map colormap (shared by the mesh shader and the legend): blue at 0, cyan, green,
// yellow, red at 1 — saturated colors so a screenshot test can find them.
#pragma once

#include <algorithm>
#include <array>

namespace viewer {

inline std::array<float, 3> heatColor(float w) {
  const float t = std::clamp(w, 0.0f, 1.0f) * 4.0f;
  if (t < 1) return {0, t, 1};
  if (t < 2) return {0, 1, 2 - t};
  if (t < 3) return {t - 2, 1, 0};
  return {1, 4 - t, 0};
}

/// The same function in GLSL.
constexpr const char* kHeatColorGlsl = R"(
vec3 heatColor(float w) {
  float t = clamp(w, 0.0, 1.0) * 4.0;
  if (t < 1.0) return vec3(0.0, t, 1.0);
  if (t < 2.0) return vec3(0.0, 1.0, 2.0 - t);
  if (t < 3.0) return vec3(t - 2.0, 1.0, 0.0);
  return vec3(1.0, 4.0 - t, 0.0);
}
)";

}  // namespace viewer
