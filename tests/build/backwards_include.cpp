// Compiled with only scad_grammar linked: the interpreter's header must not be visible, so
// this file must fail to compile (see CMakeLists.txt).
#include "interpreter/interpreter.h"

int backwardsIncludeProbe() { return 0; }
