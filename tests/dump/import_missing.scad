import("data/no_such_file.stl");
import("");
import();
