/* The OpenSCAD 2021.01 grammar. Precedence is encoded in the rule chain, lowest first:
 *   expr:  function literal, let/assert/echo prefix, `c ? a : b` (right associative)
 *   logic_or `||`, logic_and `&&`, equality `== !=`, comparison `< <= > >=`,
 *   addition `+ -`, multiplication `* / %` (all left associative),
 *   unary prefix `! + -`, exponent `^` (right associative, binds tighter than prefix minus on
 *   its left: -2^2 == -4, but its right operand is a unary: 2^-1),
 *   call: postfix `f(args)`, `e[i]`, `e.x`.
 * Statements are added to the Driver's scope stack as they are reduced, as openscad does, so
 * that a bare `{ ... }` block adds its contents to the enclosing scope.
 */
%require "3.2"
%language "c++"
%skeleton "lalr1.cc"
%define api.namespace {scad::grammar}
%define api.parser.class {Parser}
%define api.value.type variant
%define api.token.constructor
%define api.location.type {scad::ast::Location}
%define parse.error simple
%locations
%param {Driver& drv}

%code requires {
#include <memory>
#include <string>

#include "grammar/grammar.h"

namespace scad::grammar {
class Driver;
using ExprP = std::shared_ptr<ast::Expr>;
using InstP = std::shared_ptr<ast::ModuleInstantiation>;
using ExprList = std::vector<ast::ExprPtr>;
}  // namespace scad::grammar

// Spans: a rule covers its first to its last symbol; an empty rule sits where the previous
// symbol ended.
#define SCAD_LOCATION_SPAN(Current, Rhs, N)                              \
  do {                                                                   \
    if (N) {                                                             \
      (Current).file = YYRHSLOC(Rhs, 1).file;                            \
      (Current).firstLine = YYRHSLOC(Rhs, 1).firstLine;                  \
      (Current).firstColumn = YYRHSLOC(Rhs, 1).firstColumn;              \
      (Current).lastLine = YYRHSLOC(Rhs, N).lastLine;                    \
      (Current).lastColumn = YYRHSLOC(Rhs, N).lastColumn;                \
    } else {                                                             \
      (Current).file = YYRHSLOC(Rhs, 0).file;                            \
      (Current).firstLine = (Current).lastLine = YYRHSLOC(Rhs, 0).lastLine; \
      (Current).firstColumn = (Current).lastColumn = YYRHSLOC(Rhs, 0).lastColumn; \
    }                                                                    \
  } while (0)
}

%code {
#include "driver.h"
#include "nodes.h"

// openscad's parser (bison's C skeleton, YYMAXDEPTH 20000) gives up with "memory exhausted"
// when its stack reaches 20000 states; ours is a growing vector, but we stop at the same depth
// so that the same inputs fail with the same message. Reductions see every stack maximum
// (the stack only grows by shifts, and a shift is followed by a reduction or the end).
constexpr size_t kMaxParserDepth = 20000;
#define YYLLOC_DEFAULT(Current, Rhs, N)           \
  do {                                            \
    SCAD_LOCATION_SPAN(Current, Rhs, N);          \
    if (static_cast<size_t>(yystack_.size()) >= kMaxParserDepth) {     \
      drv.stackExhausted();                       \
      YYABORT;                                    \
    }                                             \
  } while (0)

scad::grammar::Parser::symbol_type scadyylex(void* yyscanner);

namespace scad::grammar {
namespace {

Parser::symbol_type yylex(Driver& drv) { return scadyylex(drv.scanner); }

using ast::ExprKind;
using ast::Op;

ExprP node(ExprKind kind, const ast::Location& loc) {
  auto e = makeNode<ast::Expr>();
  e->kind = kind;
  e->loc = loc;
  return e;
}

ExprP unary(Op op, ExprP a, const ast::Location& loc) {
  auto e = node(ExprKind::Unary, loc);
  e->op = op;
  e->operands.push_back(std::move(a));
  return e;
}

ExprP binary(Op op, ExprP a, ExprP b, const ast::Location& loc) {
  auto e = node(ExprKind::Binary, loc);
  e->op = op;
  e->operands.push_back(std::move(a));
  e->operands.push_back(std::move(b));
  return e;
}

ExprP withArgs(ExprKind kind, ast::AssignmentList args, ExprP body, const ast::Location& loc) {
  auto e = node(kind, loc);
  e->args = std::move(args);
  if (body) e->operands.push_back(std::move(body));
  return e;
}

InstP instantiation(std::string name, ast::AssignmentList args, const ast::Location& loc) {
  auto inst = makeNode<ast::ModuleInstantiation>();
  inst->name = std::move(name);
  inst->args = std::move(args);
  inst->scope = makeNode<ast::Scope>();
  inst->loc = loc;
  return inst;
}

// The scope of an instantiation is only ever filled by the parser, before the node is shared.
std::shared_ptr<ast::Scope> mutableScope(const std::shared_ptr<const ast::Scope>& s) {
  return std::const_pointer_cast<ast::Scope>(s);
}

}  // namespace
}  // namespace scad::grammar
}

%token TOK_EOF 0 "end of file"
%token TOK_ERROR "invalid token"
%token TOK_EOT "end of main file"
%token TOK_MODULE "module" TOK_FUNCTION "function" TOK_IF "if" TOK_ELSE "else"
%token TOK_LET "let" TOK_ASSERT "assert" TOK_ECHO "echo" TOK_FOR "for" TOK_EACH "each"
%token TOK_TRUE "true" TOK_FALSE "false" TOK_UNDEF "undef"
%token <std::string> TOK_ID "identifier" TOK_STRING "string" TOK_USE "use"
%token <double> TOK_NUMBER "number"
%token LE "<=" GE ">=" EQ "==" NE "!=" AND "&&" OR "||"

%precedence NO_ELSE
%precedence TOK_ELSE

%type <ExprP> expr logic_or logic_and equality comparison addition multiplication unary
%type <ExprP> exponent call primary expr_or_empty
%type <ExprP> list_comprehension_elements list_comprehension_elements_p
%type <ExprP> list_comprehension_elements_or_expr
%type <ExprList> vector_expr
%type <ast::AssignmentList> arguments_decl arguments_call
%type <ast::Assignment> argument_decl argument_call
%type <InstP> module_instantiation single_module_instantiation ifelse_statement if_statement
%type <std::string> module_id

%start input

%%

input
  : %empty
  | input TOK_USE  { if (!$2.empty()) drv.file->uses.push_back($2); }
  | input statement
  ;

statement
  : ';'
  | TOK_EOT
  | '{' inner_input '}'
  | module_instantiation  { if ($1) drv.scope().children.push_back($1); }
  | assignment
  | TOK_MODULE TOK_ID '(' arguments_decl optional_trailing_comma ')'
      { drv.scopes.push_back(makeNode<ast::Scope>()); }
    statement
      {
        auto m = makeNode<ast::ModuleDefinition>();
        m->name = std::move($2);
        m->params = std::move($4);
        m->body = drv.scopes.back();
        drv.scopes.pop_back();
        m->loc = @$;
        drv.scope().modules.push_back(std::move(m));
      }
  | TOK_FUNCTION TOK_ID '(' arguments_decl optional_trailing_comma ')' '=' expr ';'
      {
        auto f = makeNode<ast::FunctionDefinition>();
        f->name = std::move($2);
        f->params = std::move($4);
        f->body = std::move($8);
        f->loc = @$;
        drv.scope().functions.push_back(std::move(f));
      }
  ;

/* Right recursive as in openscad, so that the parser stack (see kMaxParserDepth) fills up
 * at the same depth: `{ {` costs one state per level, and each statement of a block or module
 * body stays on the stack until the block closes. Statements are still reduced, and so added
 * to their scope, in source order. */
inner_input
  : %empty
  | statement inner_input
  ;

assignment
  : TOK_ID '=' expr ';'  { drv.scope().assignments.push_back({std::move($1), std::move($3), @$}); }
  ;

module_instantiation
  : '!' module_instantiation  { $$ = std::move($2); if ($$) $$->isRoot = true; }
  | '#' module_instantiation  { $$ = std::move($2); if ($$) $$->isHighlight = true; }
  | '%' module_instantiation  { $$ = std::move($2); if ($$) $$->isBackground = true; }
  | '*' module_instantiation  { $$ = nullptr; }
  | single_module_instantiation
      { drv.scopes.push_back(mutableScope($1->scope)); }
    child_statement
      { drv.scopes.pop_back(); $$ = std::move($1); }
  | ifelse_statement  { $$ = std::move($1); }
  ;

ifelse_statement
  : if_statement %prec NO_ELSE  { $$ = std::move($1); }
  | if_statement TOK_ELSE
      {
        $1->elseScope = makeNode<ast::Scope>();
        drv.scopes.push_back(mutableScope($1->elseScope));
      }
    child_statement
      { drv.scopes.pop_back(); $$ = std::move($1); }
  ;

if_statement
  : TOK_IF '(' expr ')'
      <InstP>{
        ast::AssignmentList args;
        args.push_back({"", $3, @3});
        ast::Location loc = @1;  // the mid-rule's own @$ would be empty
        loc.lastLine = @4.lastLine;
        loc.lastColumn = @4.lastColumn;
        $$ = instantiation("if", std::move(args), loc);
        drv.scopes.push_back(mutableScope($$->scope));
      }
    child_statement
      { drv.scopes.pop_back(); $$ = std::move($5); }
  ;

child_statements
  : %empty
  | child_statements child_statement
  | child_statements assignment
  ;

child_statement
  : ';'
  | '{' child_statements '}'
  | module_instantiation  { if ($1) drv.scope().children.push_back($1); }
  ;

module_id
  : TOK_ID      { $$ = std::move($1); }
  | TOK_FOR     { $$ = "for"; }
  | TOK_LET     { $$ = "let"; }
  | TOK_ASSERT  { $$ = "assert"; }
  | TOK_ECHO    { $$ = "echo"; }
  | TOK_EACH    { $$ = "each"; }
  ;

single_module_instantiation
  : module_id '(' arguments_call ')'  { $$ = instantiation(std::move($1), std::move($3), @$); }
  ;

expr
  : logic_or  { $$ = std::move($1); }
  | TOK_FUNCTION '(' arguments_decl optional_trailing_comma ')' expr %prec NO_ELSE
      { $$ = withArgs(ExprKind::FunctionLiteral, std::move($3), std::move($6), @$); }
  | logic_or '?' expr ':' expr
      {
        $$ = node(ExprKind::Ternary, @$);
        $$->operands = {std::move($1), std::move($3), std::move($5)};
      }
  | TOK_LET '(' arguments_call ')' expr
      { $$ = withArgs(ExprKind::Let, std::move($3), std::move($5), @$); }
  | TOK_ASSERT '(' arguments_call ')' expr_or_empty
      { $$ = withArgs(ExprKind::Assert, std::move($3), std::move($5), @$); }
  | TOK_ECHO '(' arguments_call ')' expr_or_empty
      { $$ = withArgs(ExprKind::Echo, std::move($3), std::move($5), @$); }
  ;

logic_or
  : logic_and  { $$ = std::move($1); }
  | logic_or OR logic_and  { $$ = binary(Op::Or, std::move($1), std::move($3), @$); }
  ;

logic_and
  : equality  { $$ = std::move($1); }
  | logic_and AND equality  { $$ = binary(Op::And, std::move($1), std::move($3), @$); }
  ;

equality
  : comparison  { $$ = std::move($1); }
  | equality EQ comparison  { $$ = binary(Op::Equal, std::move($1), std::move($3), @$); }
  | equality NE comparison  { $$ = binary(Op::NotEqual, std::move($1), std::move($3), @$); }
  ;

comparison
  : addition  { $$ = std::move($1); }
  | comparison '>' addition  { $$ = binary(Op::Greater, std::move($1), std::move($3), @$); }
  | comparison GE addition  { $$ = binary(Op::GreaterEqual, std::move($1), std::move($3), @$); }
  | comparison '<' addition  { $$ = binary(Op::Less, std::move($1), std::move($3), @$); }
  | comparison LE addition  { $$ = binary(Op::LessEqual, std::move($1), std::move($3), @$); }
  ;

addition
  : multiplication  { $$ = std::move($1); }
  | addition '+' multiplication  { $$ = binary(Op::Add, std::move($1), std::move($3), @$); }
  | addition '-' multiplication  { $$ = binary(Op::Subtract, std::move($1), std::move($3), @$); }
  ;

multiplication
  : unary  { $$ = std::move($1); }
  | multiplication '*' unary  { $$ = binary(Op::Multiply, std::move($1), std::move($3), @$); }
  | multiplication '/' unary  { $$ = binary(Op::Divide, std::move($1), std::move($3), @$); }
  | multiplication '%' unary  { $$ = binary(Op::Modulo, std::move($1), std::move($3), @$); }
  ;

unary
  : exponent  { $$ = std::move($1); }
  | '+' unary  { $$ = std::move($2); }  /* openscad drops a unary plus: +"a" is "a" */
  | '-' unary  { $$ = unary(Op::Negate, std::move($2), @$); }
  | '!' unary  { $$ = unary(Op::Not, std::move($2), @$); }
  ;

exponent
  : call  { $$ = std::move($1); }
  | call '^' unary  { $$ = binary(Op::Power, std::move($1), std::move($3), @$); }
  ;

call
  : primary  { $$ = std::move($1); }
  | call '(' arguments_call ')'
      {
        $$ = node(ExprKind::Call, @$);
        $$->operands.push_back(std::move($1));
        $$->args = std::move($3);
      }
  | call '[' expr ']'
      {
        $$ = node(ExprKind::Index, @$);
        $$->operands = {std::move($1), std::move($3)};
      }
  | call '.' TOK_ID
      {
        $$ = node(ExprKind::Member, @$);
        $$->operands.push_back(std::move($1));
        $$->text = std::move($3);
      }
  ;

primary
  : TOK_TRUE  { $$ = node(ExprKind::Bool, @$); $$->boolValue = true; }
  | TOK_FALSE  { $$ = node(ExprKind::Bool, @$); $$->boolValue = false; }
  | TOK_UNDEF  { $$ = node(ExprKind::Undef, @$); }
  | TOK_NUMBER  { $$ = node(ExprKind::Number, @$); $$->number = $1; }
  | TOK_STRING  { $$ = node(ExprKind::String, @$); $$->text = std::move($1); }
  | TOK_ID  { $$ = node(ExprKind::Identifier, @$); $$->text = std::move($1); }
  | '(' expr ')'  { $$ = std::move($2); $$->parenthesized = true; }
  | '[' expr ':' expr ']'
      {
        $$ = node(ExprKind::Range, @$);
        $$->operands = {std::move($2), std::move($4)};
      }
  | '[' expr ':' expr ':' expr ']'
      {
        $$ = node(ExprKind::Range, @$);
        $$->operands = {std::move($2), std::move($4), std::move($6)};
      }
  | '[' optional_commas ']'  { $$ = node(ExprKind::Vector, @$); }
  | '[' vector_expr optional_commas ']'
      {
        $$ = node(ExprKind::Vector, @$);
        $$->operands = std::move($2);
      }
  ;

expr_or_empty
  : %empty  { $$ = nullptr; }
  | expr  { $$ = std::move($1); }
  ;

list_comprehension_elements
  : TOK_LET '(' arguments_call ')' list_comprehension_elements_p
      { $$ = withArgs(ExprKind::LcLet, std::move($3), std::move($5), @$); }
  | TOK_EACH list_comprehension_elements_or_expr
      {
        $$ = node(ExprKind::LcEach, @$);
        $$->operands.push_back(std::move($2));
      }
  | TOK_FOR '(' arguments_call ')' list_comprehension_elements_or_expr
      {
        // for(i = a, j = b) e is for(i = a) for(j = b) e, as openscad builds (and prints) it.
        ExprP body = std::move($5);
        for (size_t i = $3.size(); i-- > 0;) {
          ast::AssignmentList one;
          one.push_back(std::move($3[i]));
          body = withArgs(ExprKind::LcFor, std::move(one), std::move(body), @$);
        }
        $$ = std::move(body);
      }
  | TOK_FOR '(' arguments_call ';' expr ';' arguments_call ')' list_comprehension_elements_or_expr
      {
        $$ = node(ExprKind::LcForC, @$);
        $$->args = std::move($3);
        $$->args2 = std::move($7);
        $$->operands = {std::move($5), std::move($9)};
      }
  | TOK_IF '(' expr ')' list_comprehension_elements_or_expr %prec NO_ELSE
      {
        $$ = node(ExprKind::LcIf, @$);
        $$->operands = {std::move($3), std::move($5)};
      }
  | TOK_IF '(' expr ')' list_comprehension_elements_or_expr TOK_ELSE list_comprehension_elements_or_expr
      {
        $$ = node(ExprKind::LcIf, @$);
        $$->operands = {std::move($3), std::move($5), std::move($7)};
      }
  ;

list_comprehension_elements_p
  : list_comprehension_elements  { $$ = std::move($1); }
  | '(' list_comprehension_elements ')'  { $$ = std::move($2); $$->parenthesized = true; }
  ;

list_comprehension_elements_or_expr
  : list_comprehension_elements_p  { $$ = std::move($1); }
  | expr  { $$ = std::move($1); }
  ;

optional_commas
  : %empty
  | ',' optional_commas
  ;

vector_expr
  : expr  { $$.push_back(std::move($1)); }
  | list_comprehension_elements  { $$.push_back(std::move($1)); }
  | vector_expr ',' optional_commas list_comprehension_elements_or_expr
      { $$ = std::move($1); $$.push_back(std::move($4)); }
  ;

arguments_decl
  : %empty  { }
  | argument_decl  { $$.push_back(std::move($1)); }
  | arguments_decl ',' optional_commas argument_decl
      { $$ = std::move($1); $$.push_back(std::move($4)); }
  ;

argument_decl
  : TOK_ID  { $$ = ast::Assignment{std::move($1), nullptr, @$}; }
  | TOK_ID '=' expr  { $$ = ast::Assignment{std::move($1), std::move($3), @$}; }
  ;

arguments_call
  : %empty  { }
  | argument_call  { $$.push_back(std::move($1)); }
  | arguments_call ',' optional_commas argument_call
      { $$ = std::move($1); $$.push_back(std::move($4)); }
  ;

argument_call
  : expr  { $$ = ast::Assignment{"", std::move($1), @$}; }
  | TOK_ID '=' expr  { $$ = ast::Assignment{std::move($1), std::move($3), @$}; }
  ;

optional_trailing_comma
  : %empty
  | ','
  ;

%%

void scad::grammar::Parser::error(const location_type& loc, const std::string&) {
  drv.syntaxError(loc);
}
