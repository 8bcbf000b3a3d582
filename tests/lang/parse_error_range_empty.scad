// A range with an empty part.
echo([0::3]);
