// Helper: a used library whose top-level assignments echo when evaluated.
uv = echo("uv evaluated") 5;
function get_uv() = uv;
function get_dyn() = $dyn;
function get_main() = main_var;
module show() echo("show", uv, $dyn, $children);
$file_dollar = "u1 dollar";
function get_file_dollar() = $file_dollar;
