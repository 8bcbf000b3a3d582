// Exact trig values at special angles; results compared as numbers.
echo(sin(30) == 0.5, cos(60) == 0.5, sin(90) == 1, cos(90) == 0, sin(180) == 0);
echo(tan(45) == 1, tan(135) == -1, sin(45) == cos(45), sin(150) == 0.5);
echo(cos(120), sin(210), sin(330), cos(240), cos(300));
echo(sin(360) == 0, cos(360) == 1, sin(-360) == 0, sin(540) == 0);
echo(asin(0.5) == 30, acos(0.5) == 60, atan(1) == 45, atan2(1, 1) == 45);
echo([for (a = [0:30:180]) sin(a)]);
echo([for (a = [0:30:180]) cos(a)]);
