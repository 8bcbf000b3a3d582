module import_tetra() {
  import("../data/tetra.stl");
  surface("../data/heights.dat");
}
