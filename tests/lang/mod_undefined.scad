// Instantiating an unknown module.
echo("before");
no_such_module();
no_such_module(1, 2) cube();
echo("after");
