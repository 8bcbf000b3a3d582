// Two else branches.
if (true) echo(1); else echo(2); else echo(3);
