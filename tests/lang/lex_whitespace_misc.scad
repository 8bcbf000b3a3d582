// Tabs, carriage returns and runs of spaces as whitespace.
	echo(	1	,	2	);echo(4);
   	  echo  (  5  )  ;



echo(line_eight_unknown);
