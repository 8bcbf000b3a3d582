mirror([0, 0, 0]) cube();
mirror() cube();
