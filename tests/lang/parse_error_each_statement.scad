// each is only valid inside a vector.
each [1, 2, 3];
