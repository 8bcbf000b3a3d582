


echo(d1); echo([
  d2]);