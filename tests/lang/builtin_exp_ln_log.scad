echo(exp(0), exp(1), exp(-1), exp(710), exp(-1000));
echo(ln(1), ln(exp(2)), ln(0), ln(-1), ln(10));
echo(log(100), log(1000), log(1), log(0), log(-1));
echo(log(2, 8), log(3, 81), log(10, 10));
echo(exp("a"), ln(undef), log([10]));
echo(exp(), ln(), log());
echo(log(1, 2, 3));
