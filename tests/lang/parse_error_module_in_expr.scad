// A module definition in an expression position.
x = module m() {};
