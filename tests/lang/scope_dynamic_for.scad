// $ variables as loop variables.
module show() echo("show", $i);
for ($i = [0:2]) show();
$i = "top";
show();
echo([for ($j = [1:2]) let (k = $j) k]);
