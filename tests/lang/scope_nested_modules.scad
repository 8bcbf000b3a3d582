// Module definitions nested in modules are local to them.
module outer() {
  module helper() echo("helper inside outer");
  helper();
}
outer();
helper();
module a() { module b() { module c() echo("c"); c(); } b(); }
a();
