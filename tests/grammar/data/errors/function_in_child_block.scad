for (i = [1:2])
  function f() = 1;
