#include "ast_print.h"

#include <cmath>
#include <cstdio>

namespace scad::test {

namespace {

// Enough of openscad's number format for the test corpus: 6 significant digits, exponent
// without leading zeros.
std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  std::string s(buf);
  auto e = s.find('e');
  if (e != std::string::npos) {
    size_t digits = e + 2;
    while (digits + 1 < s.size() && s[digits] == '0') s.erase(digits, 1);
  }
  return s;
}

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string join(const std::vector<ast::ExprPtr>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + printExpr(*v[i]);
  return s;
}

std::string body(const ast::Expr& e) {
  return e.operands.empty() ? "" : " " + printExpr(*e.operands[0]);
}

}  // namespace

std::string printArgs(const ast::AssignmentList& args) {
  std::string s;
  for (size_t i = 0; i < args.size(); ++i) {
    if (i) s += ", ";
    if (!args[i].name.empty()) s += args[i].name + (args[i].expr ? " = " : "");
    if (args[i].expr) s += printExpr(*args[i].expr);
  }
  return s;
}

std::string printExpr(const ast::Expr& e) {
  using K = ast::ExprKind;
  const auto& o = e.operands;
  switch (e.kind) {
    case K::Undef:
      return "undef";
    case K::Bool:
      return e.boolValue ? "true" : "false";
    case K::Number:
      return number(e.number);
    case K::String:
      return quoted(e.text);
    case K::Identifier:
      return e.text;
    case K::Vector:
      return "[" + join(o) + "]";
    case K::Range:
      return "[" + printExpr(*o[0]) + " : " + printExpr(*o[1]) +
             (o.size() == 3 ? " : " + printExpr(*o[2]) : "") + "]";
    case K::Unary:
      return ast::opSymbol(e.op) + printExpr(*o[0]);
    case K::Binary:
      return "(" + printExpr(*o[0]) + " " + ast::opSymbol(e.op) + " " + printExpr(*o[1]) + ")";
    case K::Ternary:
      return "(" + printExpr(*o[0]) + " ? " + printExpr(*o[1]) + " : " + printExpr(*o[2]) + ")";
    case K::Call: {
      std::string callee = o[0]->kind == K::Identifier ? o[0]->text : "(" + printExpr(*o[0]) + ")";
      return callee + "(" + printArgs(e.args) + ")";
    }
    case K::Index:
      return printExpr(*o[0]) + "[" + printExpr(*o[1]) + "]";
    case K::Member:
      return printExpr(*o[0]) + "." + e.text;
    case K::Let:
      return "let(" + printArgs(e.args) + ")" + body(e);
    case K::Assert:
      return "assert(" + printArgs(e.args) + ")" + body(e);
    case K::Echo:
      return "echo(" + printArgs(e.args) + ")" + body(e);
    case K::FunctionLiteral:
      return "function(" + printArgs(e.args) + ")" + body(e);
    case K::LcFor:
      return "for(" + printArgs(e.args) + ") (" + printExpr(*o[0]) + ")";
    case K::LcForC:
      return "for(" + printArgs(e.args) + ";" + printExpr(*o[0]) + ";" + printArgs(e.args2) + ") " +
             printExpr(*o[1]);
    case K::LcIf:
      return "if(" + printExpr(*o[0]) + ") (" + printExpr(*o[1]) + ")" +
             (o.size() == 3 ? " else (" + printExpr(*o[2]) + ")" : "");
    case K::LcEach:
      return "each (" + printExpr(*o[0]) + ")";
    case K::LcLet:
      return "let(" + printArgs(e.args) + ") (" + printExpr(*o[0]) + ")";
  }
  return "?";
}

}  // namespace scad::test
