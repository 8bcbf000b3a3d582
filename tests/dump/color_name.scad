color("red") cube();
color("SteelBlue") cube();
color(c = "lime") cube();
color("rebeccapurple") cube();
