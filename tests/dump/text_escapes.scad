text("a\"b\\c\td");
text("\u00e9t\u00e9");
