if (true) echo("then") cube();
let (x = 1) echo(x) sphere();
for (i = [0 : 1]) if (i) cube(i);
