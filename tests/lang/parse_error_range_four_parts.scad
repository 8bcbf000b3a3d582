// A range with three colons.
echo([0:1:2:3]);
