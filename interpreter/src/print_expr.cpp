// printExpr: openscad's text form of an expression (function values, assertion messages).
#include "value.h"

namespace scad {

std::string printExpr(const ast::Expr& e) {
  (void)e;
  return std::string();
}

}  // namespace scad
