import("a\"b\\.stl", layer = "l\"y");
surface("q\"s");
polyhedron(points = ["a\"b"], faces = [["c\\"]]);
polygon(points = "x\"y");
text(text = "t", font = "q\"uote\\");
