// let as a statement.
let (a = 1, b = a + 1) echo(a, b);
let (x = 5) { echo(x); let (x = x + 1) echo(x); }
let ($s = "dyn") m();
module m() echo($s);
let () echo("empty let");
