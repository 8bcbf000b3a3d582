#%cube();
%#sphere();
!#cylinder();
