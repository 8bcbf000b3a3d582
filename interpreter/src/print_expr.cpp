// printExpr: openscad 2021.01's text form of an expression, as echo prints function values
// and assert prints its condition. Binary operators and ternaries are fully parenthesised,
// source parentheses are not kept, list-comprehension bodies are wrapped in parentheses.
#include <string>

#include "value.h"

namespace scad {

namespace {

void print(std::string& out, const ast::Expr& e);

void printOperand(std::string& out, const std::vector<ast::ExprPtr>& operands, size_t i) {
  if (i < operands.size() && operands[i]) print(out, *operands[i]);
}

void printArgs(std::string& out, const ast::AssignmentList& args) {
  bool first = true;
  for (const ast::Assignment& a : args) {
    if (!first) out += ", ";
    first = false;
    if (!a.name.empty()) {
      out += a.name;
      if (a.expr) out += " = ";
    }
    if (a.expr) print(out, *a.expr);
  }
}

bool isComprehension(const ast::Expr& e) {
  switch (e.kind) {
    case ast::ExprKind::LcFor:
    case ast::ExprKind::LcForC:
    case ast::ExprKind::LcIf:
    case ast::ExprKind::LcEach:
    case ast::ExprKind::LcLet:
      return true;
    default:
      return false;
  }
}

// "(" body ")", as openscad wraps list-comprehension bodies.
void printWrapped(std::string& out, const std::vector<ast::ExprPtr>& operands, size_t i) {
  out += '(';
  printOperand(out, operands, i);
  out += ')';
}

void print(std::string& out, const ast::Expr& e) {
  const auto& ops = e.operands;
  switch (e.kind) {
    case ast::ExprKind::Undef:
      out += "undef";
      return;
    case ast::ExprKind::Bool:
      out += e.boolValue ? "true" : "false";
      return;
    case ast::ExprKind::Number:
      appendNumber(out, e.number);
      return;
    case ast::ExprKind::String:
      appendQuotedString(out, e.text);
      return;
    case ast::ExprKind::Identifier:
      out += e.text;
      return;
    case ast::ExprKind::Vector: {
      out += '[';
      for (size_t i = 0; i < ops.size(); ++i) {
        if (i) out += ", ";
        printOperand(out, ops, i);
      }
      out += ']';
      return;
    }
    case ast::ExprKind::Range:
      out += '[';
      printOperand(out, ops, 0);
      out += " : ";
      printOperand(out, ops, 1);
      if (ops.size() > 2) {
        out += " : ";
        printOperand(out, ops, 2);
      }
      out += ']';
      return;
    case ast::ExprKind::Unary:
      // Unary plus is not printed (openscad drops it when parsing).
      if (e.op == ast::Op::Not) out += '!';
      if (e.op == ast::Op::Negate) out += '-';
      printOperand(out, ops, 0);
      return;
    case ast::ExprKind::Binary:
      out += '(';
      printOperand(out, ops, 0);
      out += ' ';
      out += ast::opSymbol(e.op);
      out += ' ';
      printOperand(out, ops, 1);
      out += ')';
      return;
    case ast::ExprKind::Ternary:
      out += '(';
      printOperand(out, ops, 0);
      out += " ? ";
      printOperand(out, ops, 1);
      out += " : ";
      printOperand(out, ops, 2);
      out += ')';
      return;
    case ast::ExprKind::Call: {
      bool plainName = !ops.empty() && ops[0] && ops[0]->kind == ast::ExprKind::Identifier;
      if (plainName) {
        printOperand(out, ops, 0);
      } else {
        printWrapped(out, ops, 0);
      }
      out += '(';
      printArgs(out, e.args);
      out += ')';
      return;
    }
    case ast::ExprKind::Index:
      printOperand(out, ops, 0);
      out += '[';
      printOperand(out, ops, 1);
      out += ']';
      return;
    case ast::ExprKind::Member:
      printOperand(out, ops, 0);
      out += '.';
      out += e.text;
      return;
    case ast::ExprKind::Let:
      out += "let(";
      printArgs(out, e.args);
      out += ") ";
      printOperand(out, ops, 0);
      return;
    case ast::ExprKind::Assert:
    case ast::ExprKind::Echo:
      out += e.kind == ast::ExprKind::Assert ? "assert(" : "echo(";
      printArgs(out, e.args);
      out += ')';
      if (!ops.empty() && ops[0]) {
        out += ' ';
        print(out, *ops[0]);
      }
      return;
    case ast::ExprKind::FunctionLiteral:
      out += "function(";
      printArgs(out, e.args);
      out += ") ";
      printOperand(out, ops, 0);
      return;
    case ast::ExprKind::LcFor: {
      // openscad prints `for (i = a, j = b)` as nested single-variable loops.
      size_t n = e.args.size();
      if (n == 0) {
        out += "for() ";
        printWrapped(out, ops, 0);
        return;
      }
      for (size_t i = 0; i < n; ++i) {
        out += "for(";
        printArgs(out, ast::AssignmentList{e.args[i]});
        out += ") (";
      }
      printOperand(out, ops, 0);
      out.append(n, ')');
      return;
    }
    case ast::ExprKind::LcForC:
      out += "for(";
      printArgs(out, e.args);
      out += ';';
      printOperand(out, ops, 0);
      out += ';';
      printArgs(out, e.args2);
      out += ") ";
      printOperand(out, ops, 1);
      return;
    case ast::ExprKind::LcIf:
      out += "if(";
      printOperand(out, ops, 0);
      out += ") ";
      printWrapped(out, ops, 1);
      if (ops.size() > 2 && ops[2]) {
        out += " else ";
        printWrapped(out, ops, 2);
      }
      return;
    case ast::ExprKind::LcEach:
      out += "each ";
      printWrapped(out, ops, 0);
      return;
    case ast::ExprKind::LcLet:
      out += "let(";
      printArgs(out, e.args);
      out += ") ";
      // A plain expression body is an ordinary let expression to openscad (printed bare);
      // a comprehension body is wrapped.
      if (!ops.empty() && ops[0] && isComprehension(*ops[0])) {
        printWrapped(out, ops, 0);
      } else {
        printOperand(out, ops, 0);
      }
      return;
  }
}

}  // namespace

std::string printExpr(const ast::Expr& e) {
  std::string out;
  print(out, e);
  return out;
}

void appendQuotedString(std::string& out, const std::string& s) {
  out += '"';
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        out += c;
    }
  }
  out += '"';
}

}  // namespace scad
