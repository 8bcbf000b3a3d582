// center is only honoured when it is a real bool
cube(1, center = "yes");
cube(1, center = 1);
cube(1, center = [true]);
cube(1, center = undef);
