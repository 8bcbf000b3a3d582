// args: -D size=3 -D $fn=10
cube(size);
sphere();
