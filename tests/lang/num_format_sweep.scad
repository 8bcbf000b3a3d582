// Number formatting across magnitudes and digit patterns.
for (e = [-12:12]) echo(e, 10 ^ e, 1.234567 * 10 ^ e, -9.8765432 * 10 ^ e, 5 * 10 ^ e, 1 / 3 * 10 ^ e);
for (x = [0.5, 1.5, 0.05, 0.15, 0.25, 0.35, 2.675, 1.0005, 100.0005, 999999.5, 9999995, 0.00001, 0.000012345]) echo(x);
