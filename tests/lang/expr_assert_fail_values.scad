// The printed condition keeps its expression text.
echo(assert(1 + 1 == 3 && !false || [] , "arith") 1);
