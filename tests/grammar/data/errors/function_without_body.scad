function f(x) = ;
