// Ranges are values and echo as [begin : step : end].
echo([0:5]);
echo([0:2:10]);
echo([1.5:0.5:3]);
echo([-3:-1]);
echo([0:0]);
echo([5:1]);
echo([10:-2:0]);
r = [0:3];
echo(r, str(r), is_list(r));
echo([1e6:1e7]);
echo([0:1/3:1]);
