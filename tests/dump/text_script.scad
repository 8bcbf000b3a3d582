text("a", script = "xx");
text("a", script = "");
text("a", script = "ARAB");
text("a", script = "ARAB", direction = "ttb");
text("a", script = "zzzzzz");
text("a", script = 5);
text("", script = "Latn");
text("a", 5, "f", "extra");
