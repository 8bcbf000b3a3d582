x = 3;
if (x > 2) cube(); else sphere();
if (x < 2) cube(); else sphere();
if (x > 2) { cube(); sphere(); }
