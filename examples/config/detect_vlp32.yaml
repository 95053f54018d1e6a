# Point-cloud detector for 16/32-beam sensors (VLP-16, VLP-32, HDL-32): the vlp32 preset,
# with the keys that differ from hdl64. Rings are 1-2 degrees apart, so neighbour distances
# grow faster with range and fewer points make a full score.
detector:
  preset: vlp32
  voxel_leaf_m: 0.1
  ground: {band_edges_m: [0, 6, 12, 20, 30, 45, 60], min_cell_points: 10}
  cluster: {tolerance_m: 0.7, min_tolerance_m: 0.2, tolerance_per_m: 0.03, max_tolerance_m: 1.0, min_points: 4}
  classify:
    Car: {full_score_points: 50}
    Pedestrian: {full_score_points: 12}
    Cyclist: {full_score_points: 15}
