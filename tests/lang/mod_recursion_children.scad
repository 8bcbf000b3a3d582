// Modules recursing through their children.
module nest(n) { if (n > 0) nest(n - 1) children(); else children(); }
nest(3) echo("leaf at", $parent_modules);
