module m( { }
