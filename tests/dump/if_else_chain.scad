for (k = [0 : 2]) if (k == 0) cube(); else if (k == 1) sphere(); else cylinder();
