module m() {
  cube(