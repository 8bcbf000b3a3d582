// Empty statements and stray semicolons.
;
;;
echo(1);;
{ }
{ ; }
{ echo(2); };
;;; echo(3);
