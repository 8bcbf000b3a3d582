projection() cube();
