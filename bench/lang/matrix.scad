// Vector and matrix arithmetic: products of 4x4 matrices and transforms of 20,000 points.
function rot(a) = [[cos(a), -sin(a), 0, 0], [sin(a), cos(a), 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
function chain(n, m = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) =
  n == 0 ? m : chain(n - 1, m * rot(n));
m = chain(3000);
echo(m[0]);
pts = [for (i = [0:19999]) [i, i % 7, i % 11, 1]];
moved = [for (p = pts) m * p];
echo(len(moved), moved[19999]);
echo(norm([for (p = moved) p[0]]) > 0, cross([1, 0, 0], [0, 1, 0]));
