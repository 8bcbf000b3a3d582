// intersection_for evaluates its body for each value.
intersection_for (i = [0:2]) echo("i", i);
intersection_for (i = [0:1], j = [5, 6]) echo(i, j);
intersection_for (c = "ab") echo(c);
intersection_for (i = []) echo("never");
