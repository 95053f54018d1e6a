preset: kitti
history_length: 100000000
