// Helper: shadowed by tests/lang/lib/defs.scad, which is found first (relative to the includer).
echo("WRONG: libpath/lib/defs.scad was included");
