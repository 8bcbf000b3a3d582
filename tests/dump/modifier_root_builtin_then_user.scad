module m() cube();
!sphere();
!m();
