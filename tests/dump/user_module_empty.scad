module nothing() {}
nothing();
module one() cube();
one();
nothing() cube();
