// a twisted, scaled single extrusion: vertex and facet counts must match too
// compare: counts
linear_extrude(height=8, twist=120, scale=[0.5,1.5]) circle(4, $fn=16);
