import(file = 3);
import(file = true);
import(file = [1, 2]);
