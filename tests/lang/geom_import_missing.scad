// import and surface of files that do not exist.
echo("before");
import("no_such_file.stl");
surface(file = "no_such_heightmap.dat");
import();
echo("after");
