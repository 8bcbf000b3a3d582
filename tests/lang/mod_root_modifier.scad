// The ! root modifier.
echo("first");
!echo("root");
echo("last");
