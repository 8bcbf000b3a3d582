// Relational operators on numbers.
echo(1 < 2, 2 < 1, 1 < 1);
echo(1 <= 2, 2 <= 1, 1 <= 1);
echo(1 > 2, 2 > 1, 1 > 1);
echo(1 >= 2, 2 >= 1, 1 >= 1);
echo(1 == 1, 1 == 1.0, 1 != 1, 1 != 2);
echo(0 == -0, 0.1 + 0.2 == 0.3);
nan = 0 / 0; inf = 1 / 0;
echo(nan == nan, nan != nan, nan < 1, nan > 1, nan <= nan);
echo(inf == inf, inf > 1e308, -inf < -1e308, inf == -inf);
