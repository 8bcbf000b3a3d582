// cylinder default
// compare: counts
cylinder();
