// Quicksort over 20,000 numbers with list comprehensions.
function quicksort(v) =
  len(v) <= 1 ? v
  : let (pivot = v[floor(len(v) / 2)],
         less = [for (x = v) if (x < pivot) x],
         equal = [for (x = v) if (x == pivot) x],
         greater = [for (x = v) if (x > pivot) x])
    concat(quicksort(less), equal, quicksort(greater));
data = rands(0, 1000000, 20000, 42);
sorted = quicksort(data);
echo(len(sorted), sorted[0], sorted[9999], sorted[19999]);
echo(len([for (i = [1:len(sorted) - 1]) if (sorted[i - 1] > sorted[i]) i]));
