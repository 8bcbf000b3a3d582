text(42);
text(size = "big");
text("ok", halign = 3);
