circle("r");
circle([1]);
circle(r = undef);
circle(1, 2);
