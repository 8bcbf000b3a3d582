translate([1, 0, 0]) {
  module m() cube();
}
