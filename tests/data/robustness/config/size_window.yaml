classes:
  Car:
    size_window: 5000000
