// nothing here
/* no geometry */
x = 1;
