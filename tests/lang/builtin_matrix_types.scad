// One-argument builtins on every value type.
vals = [undef, true, -2.5, "", "sé", [], [3, 4], [0:2], function(x) x];
for (v = vals) {
  echo(v, abs(v), sign(v), floor(v), ceil(v), round(v), sqrt(v), exp(v), ln(v), log(v));
  echo(v, sin(v), cos(v), tan(v), asin(v), acos(v), atan(v));
  echo(v, len(v), norm(v), str(v), chr(v), ord(v), min(v), max(v), concat(v));
  echo(v, is_undef(v), is_bool(v), is_num(v), is_string(v), is_list(v), is_function(v));
}
