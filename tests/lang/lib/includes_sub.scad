// Helper: includes a file in a subfolder, relative to this file.
include <sub/inner.scad>
includes_sub_var = "includes_sub var";
