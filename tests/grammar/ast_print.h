// Test helper: prints an expression the way openscad 2021.01 prints a function literal's body,
// so a parse can be compared with openscad's own parse of the same text
// (`echo(function() E)` shows every implicit parenthesis).
#pragma once

#include <string>

#include "grammar/grammar.h"

namespace scad::test {

std::string printExpr(const ast::Expr& e);
std::string printArgs(const ast::AssignmentList& args);

}  // namespace scad::test
