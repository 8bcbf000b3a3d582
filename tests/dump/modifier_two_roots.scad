!cube();
!sphere();
