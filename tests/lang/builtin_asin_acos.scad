echo(asin(0), asin(0.5), asin(1), asin(-1), asin(sqrt(2) / 2));
echo(acos(1), acos(0.5), acos(0), acos(-1), acos(-0.5));
echo(asin(2), acos(-2));
echo(asin(0 / 0), acos(1 / 0));
echo(asin("a"), acos(undef), asin([0]));
echo(asin(), acos(1, 2));
