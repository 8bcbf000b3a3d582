// A chain of hulled segments between consecutive points of a helix, unioned.
pts = [for (i = [0:12]) [5 * cos(i * 40), 5 * sin(i * 40), i * 0.8]];
for (i = [0:len(pts) - 2]) hull() {
  translate(pts[i]) sphere(0.8, $fn = 12);
  translate(pts[i + 1]) sphere(0.8, $fn = 12);
}
