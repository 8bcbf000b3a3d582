a = 5;
echo(use <= 3);
