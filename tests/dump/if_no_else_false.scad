if (false) cube();
if (true) {}
if (undef) cube(); else {}
cube();
