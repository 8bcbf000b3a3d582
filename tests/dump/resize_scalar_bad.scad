resize(3) cube();
resize() cube();
resize("a") cube();
resize([1, "x", 2]) cube();
