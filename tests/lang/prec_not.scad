// Logical not and its precedence.
echo(!true, !false, !!true, !!!true);
echo(!0, !1, !-1, !"", !"a", ![], ![0], !undef);
echo(!true && false, !(true && false));
echo(!false || false);
echo(!1 + 1);
echo(-!true);
echo(!1 < 2);
echo(!0.0, !nan, !(0/0));
