text("hi", size = 5, font = "Liberation Sans:style=Bold", halign = "center", valign = "top",
     spacing = 1.5, direction = "ttb", language = "de", script = "latin");
text("hi", 3, "Sans", "right", "bottom", 2, "rtl", "fr", "Cyrl");
