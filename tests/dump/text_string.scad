text("hello");
text(text = "abc", size = 4);
