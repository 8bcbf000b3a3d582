// a file that does not exist (openscad: the same warning, then the empty-object message)
// expect-exit: 1
// expect-stderr: WARNING: Can't open import file
// expect-stderr: no_such_file.stl', import() at line 6
// expect-stderr: Current top level object is empty.
import("no_such_file.stl");
