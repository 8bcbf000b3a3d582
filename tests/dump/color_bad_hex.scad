color("#12") cube();
color("#gg0000") cube();
color("#1234567") cube();
color("#") cube();
