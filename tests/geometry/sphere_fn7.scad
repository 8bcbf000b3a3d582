// odd fragment count: (7+1)/2 rings
// compare: counts
sphere(r = 3, $fn = 7);
