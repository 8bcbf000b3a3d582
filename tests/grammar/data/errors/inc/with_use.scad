use <../lib_missing.scad>
use <bad_lib.scad>
