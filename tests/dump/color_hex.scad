color("#ff0000") cube();
color("#00FF80") cube();
color("#f80") cube();
color("#f80c") cube();
color("#12345678") cube();
