nosuchmodule();
cube();
nosuchmodule() sphere();
