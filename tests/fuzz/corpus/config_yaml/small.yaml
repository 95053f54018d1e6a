history_length: 8
classes:
  Car: {beta: 4.0, size_window: 3, process: {accel: 2.0}}
