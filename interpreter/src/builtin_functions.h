// The builtin functions of OpenSCAD 2021.01 (all but parent_module, which needs the
// evaluator's module stack), with openscad's argument handling and warning texts.
//
// Builtin functions in 2021.01 ignore argument names: every argument counts by position
// (atan2(x=1, y=0) is atan2(1, 0)). The exceptions are dxf_dim/dxf_cross, whose parameters
// are named.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "log.h"
#include "value.h"

namespace scad {

struct CallArgument {
  std::string name;  // empty = positional
  Value value;
};
using Arguments = std::vector<CallArgument>;
using BuiltinFunction = Value (*)(const Arguments& args, Log& log, const ast::Location& loc);

/// The builtin function called `name`, or nullptr when there is none (user functions
/// shadow builtins; that is the evaluator's business).
BuiltinFunction findBuiltinFunction(const std::string& name);

/// Reseeds the generator rands() uses when called without a seed (openscad seeds it from the
/// clock at startup; a seeded rands() call reseeds it and later unseeded calls continue that
/// sequence).
void seedRandomGenerator(uint32_t seed);

/// Degree versions of the inverse trigonometric functions, exact where openscad's are
/// (asin(0.5) == 30, acos(sqrt(3)/2) == 30, atan(sqrt(3)) == 60, atan2(1, 1) == 45, ...).
double asin_degrees(double x);
double acos_degrees(double x);
double atan_degrees(double x);
double atan2_degrees(double y, double x);

}  // namespace scad
