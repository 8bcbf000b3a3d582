echo(version());
echo(version_num());
echo(len(version()), is_list(version()), is_num(version_num()));
echo(version_num() >= 20210100);
echo(version(1));
