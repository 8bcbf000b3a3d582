rotate(90) cube();
rotate(a = 45) cube();
rotate(30) square();
rotate(-180) cube();
