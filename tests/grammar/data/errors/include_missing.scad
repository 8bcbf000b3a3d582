include <nofile.scad>
echo(1);
