{
  use <nofile.scad>
}
