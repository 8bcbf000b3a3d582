union();
union() {}
union() { union(); }
