// if without a condition.
if () echo("no condition");
