// The error is the end of the file.
module m() {
  echo(1);
