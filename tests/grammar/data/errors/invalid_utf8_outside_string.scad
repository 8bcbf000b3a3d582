echo(1);
x = 1 ÿþ 2;
