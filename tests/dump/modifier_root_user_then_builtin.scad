module m() cube();
!m();
!sphere();
