// if with two conditions.
if (true, false) echo("two conditions");
