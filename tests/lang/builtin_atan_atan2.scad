echo(atan(0), atan(1), atan(-1), atan(1 / 0), atan(-1 / 0), atan(sqrt(3)));
echo(atan2(1, 1), atan2(1, 0), atan2(0, -1), atan2(-1, -1), atan2(0, 0), atan2(-0, -1));
echo(atan2(1 / 0, 1 / 0), atan2(1, 1 / 0));
echo(atan("a"), atan2("a", 1), atan2(1), atan2(undef, 1));
echo(atan(), atan2());
