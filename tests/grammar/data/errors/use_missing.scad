use <nofile.scad>
echo(1);
