square("a");
square([1, 2, 3]);
square([1]);
square([1, "b"]);
square(1, 2, 3);
