x = 1; include <nothing
