// A used file's variables are evaluated again for every call into it; it sees $ variables of the caller but not the main file's variables.
use <lib/use_evaluated.scad>
main_var = "main";
$dyn = "main dyn";
echo(get_uv(), get_uv());
echo(get_dyn());
echo(get_main());
show();
show($dyn = "arg") echo(1);
echo(get_file_dollar());
