// compare: counts
// twist into a top flattened to a line by scale [1,0]: openscad takes the other diagonal there
linear_extrude(height=10, twist=90, scale=[1,0]) square(5);
