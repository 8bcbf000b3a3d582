// else with no if.
echo(1);
else echo(2);
