// Extrusions, projection, text, import and surface: argument evaluation only.
linear_extrude(height = 2) echo("linear");
linear_extrude(height = 2, twist = 90, slices = 4, scale = 0.5, center = true) echo("linear twisted");
linear_extrude(height = "a") echo("linear bad height");
linear_extrude(2) echo("linear positional");
rotate_extrude() echo("rotate");
rotate_extrude(angle = 180, $fn = 8) echo("rotate angle");
projection(cut = true) echo("projection");
echo("text next");
text("hi", size = 5);
text();
text(t = 3);
echo("extrude done");
