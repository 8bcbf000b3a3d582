// Every numeric builtin given a string, a vector and undef.
for (arg = ["s", [1], undef]) {
  echo(abs(arg), sign(arg), sin(arg), cos(arg), tan(arg), asin(arg), acos(arg), atan(arg));
  echo(floor(arg), ceil(arg), round(arg), sqrt(arg), exp(arg), ln(arg), log(arg));
}
