// dxf_dim and dxf_cross without a readable file.
echo(dxf_dim());
echo(dxf_cross());
echo(dxf_dim(file = "missing.dxf", name = "x"));
echo(dxf_cross(file = "missing.dxf"));
echo("after");
