// compare: counts
// twist + non-uniform scale: the helix slice count alone
linear_extrude(height=10, twist=50, scale=[1,0.5]) circle(3, $fn=7);
