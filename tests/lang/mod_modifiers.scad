// The modifiers ! # % * on statements.
module m(s) echo(s);
m("plain");
#m("highlight");
%m("background");
*m("disabled");
*echo("disabled echo");
#echo("highlighted echo");
%echo("background echo");
**m("double disabled");
#%m("two modifiers");
