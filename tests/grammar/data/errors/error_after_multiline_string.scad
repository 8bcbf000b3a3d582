x = "a
b
c" + ;
