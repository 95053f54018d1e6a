history_length: [1, 2]
