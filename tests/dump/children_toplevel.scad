children();
children(0);
echo($children);
cube();
