// Strings that are not valid UTF-8 (see value_oracle_test.cpp).
echo(len("√("), len("ab√"), len("‚Ç"), "√("[0], "ab√"[2], ord("√("), search("√(", "a√("));
echo(ord(["√("]), str("√(", "√©"), "√(" == "√(", chr(65));
