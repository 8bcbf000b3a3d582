// A failing assert without a message prints the condition.
v = [1, 2];
echo(assert(len(v) == 3) "unreached");
