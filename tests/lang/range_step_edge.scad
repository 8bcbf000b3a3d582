// Zero, negative, fractional and non-finite steps and bounds.
echo([for (i = [0:0:3]) i]);
echo([for (i = [0:-1:-3]) i]);
echo([for (i = [0:0.3:1]) i]);
echo([for (i = [1:0.1:1.5]) i]);
echo([for (i = [0:1/0:5]) i]);
echo([for (i = [0:1:0/0]) i]);
echo([for (i = [0/0:1:3]) i]);
echo([for (i = [0:1e-300:1e-299]) i]);
echo([for (i = [0:3.5]) i]);
echo([for (i = [0.5:3]) i]);
