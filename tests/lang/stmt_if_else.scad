// if / else statements.
if (true) echo("t1");
if (false) echo("never");
if (true) echo("t2"); else echo("never");
if (false) echo("never"); else echo("e1");
if (1 > 2) echo("never"); else if (2 > 1) echo("elif"); else echo("never");
if (false) { echo("never"); } else if (false) { echo("never"); } else { echo("final else"); }
if (true) if (false) echo("never"); else echo("dangling else binds inner");
if (undef) echo("never"); else echo("undef is false");
if (nope) echo("never"); else echo("unknown is false");
x = 3;
if (x == 3) { echo("block", x); echo("two statements"); }
