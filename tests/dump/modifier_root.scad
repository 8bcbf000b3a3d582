cube();
!sphere();
cylinder();
