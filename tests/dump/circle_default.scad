circle();
