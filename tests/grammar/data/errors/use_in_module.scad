module m() { use <nofile.scad> }
