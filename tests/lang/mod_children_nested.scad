// children() refers to the children of the module that contains it.
module outer() { inner() children(); }
module inner() { echo("inner has", $children); children(); }
outer() echo("outer child");
module each_child() for (i = [0:$children - 1]) { echo("child", i); children(i); }
each_child() { echo("a"); echo("b"); }
module none_given() children();
none_given();
