// A function literal without a body.
f = function(x);
