module here() echo("here");
