// Function literals made in a comprehension: openscad 2021.01 gives every one the last loop value.
fs = [for (i = [0:2]) function() i]; echo([for (f = fs) f()]);
