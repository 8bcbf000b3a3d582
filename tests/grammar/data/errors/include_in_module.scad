module m() {
  include <inc/body.scad>
}
m();
