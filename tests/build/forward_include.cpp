// Compiled with only scad_grammar linked: grammar's own header is visible and this compiles.
#include "grammar/grammar.h"

int forwardIncludeProbe() { return static_cast<int>(scad::ast::ExprKind::Number); }
