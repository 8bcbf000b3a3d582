// A list comprehension for without a body.
echo([for (i = [0:3])]);
