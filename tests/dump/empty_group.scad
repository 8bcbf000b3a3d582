group() {}
union() { group() {} }
{}
{ cube(); }
