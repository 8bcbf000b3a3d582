echo((1);
