// A $ variable set by a parent module is seen by its children.
module parent() { $depth = 1; children(); }
module parent2() { $depth = $depth + 1; children(); }
module leaf() { echo("depth", $depth); }
$depth = 0;
leaf();
parent() leaf();
parent() parent2() leaf();
parent() parent2() parent2() leaf();
parent() { leaf(); echo("block sees", $depth); }
