text();
