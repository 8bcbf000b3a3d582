module m() { children(); }
m($fn = 7) sphere();
module n() { $fa = 4; children(0); }
n() circle();
