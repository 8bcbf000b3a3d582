#for (i = [0 : 1]) cube(i + 1);
%if (true) sphere();
#echo("x") cube();
