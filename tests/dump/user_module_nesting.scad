module a() { b(); b(); }
module b() { c(); }
module c() { cube(); }
a();
