// A keyword used as a variable name.
function = 3;
