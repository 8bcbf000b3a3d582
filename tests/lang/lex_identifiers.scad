// Identifier forms: letters, digits, underscores, $ names, digit-leading names.
a = 1; A = 2; _ = 3; _a_ = 4; a1 = 5; abc_DEF_123 = 6;
echo(a, A, _, _a_, a1, abc_DEF_123);
$a = 7; $_ = 8; $1 = 9;
echo($a, $_, $1);
1a = 10; 99bottles = 11; 0_0 = 12;
echo(1a, 99bottles, 0_0);
verylongidentifiernamethatgoesonandonandonandonforalongtime = 13;
echo(verylongidentifiernamethatgoesonandonandonandonforalongtime);
modules = 14; functions = 15; iff = 16; elsewhere = 17; undefined = 18; trueish = 19;
echo(modules, functions, iff, elsewhere, undefined, trueish);
