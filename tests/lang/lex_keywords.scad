// The constant keywords and their types.
echo(true, false, undef);
echo(is_bool(true), is_bool(false), is_undef(undef));
echo(true == 1, false == 0, undef == undef);
echo(!true, !false, !undef);
echo([true, false, undef]);
t = true; f = false; u = undef;
echo(t, f, u);
echo(str(true), str(false), str(undef));
