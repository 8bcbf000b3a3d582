module m() { echo($fn); sphere(); }
m($fn = 5);
let ($fs = 0.1) circle();
for ($fa = [3, 4]) circle();
