else cube();
