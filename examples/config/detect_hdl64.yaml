# Point-cloud detector and LiDAR odometry for 64-beam sensors (HDL-64, KITTI), the values of
# the hdl64 preset written out. Sensor frame: x forward, y left, z up, origin at the LiDAR.
detector:
  preset: hdl64
  crop: {min_range_m: 2.0, max_range_m: 50.0, min_z_m: -3.0, max_z_m: 1.0}
  voxel_leaf_m: 0.1               # below the smallest neighbour distance, or near objects split
  ground:
    method: ransac_bands          # ransac_bands | morphological (measured in docs/detect.md)
    sensor_height_m: 0            # m above the road; 0: measured in each frame
    sectors: 16                   # azimuth sectors of 22.5 degrees
    band_edges_m: [0, 6, 12, 18, 26, 36, 50, 80]
    distance_threshold_m: 0.2     # kerbs (15 cm) stay ground
    max_slope_deg: 15
    max_step_m: 0.35
    seed_margin_m: 0.4
    min_cell_points: 20
    ransac_iterations: 60
    pmf_cell_m: 0.5
    pmf_max_window_m: 6.0
    pmf_slope: 0.7
    pmf_initial_distance_m: 0.15
    pmf_max_distance_m: 2.0
  cluster:
    method: conditional           # euclidean | conditional
    tolerance_m: 0.45             # euclidean only
    min_tolerance_m: 0.08         # conditional: min(max, min + per_m * range)
    tolerance_per_m: 0.006
    max_tolerance_m: 0.35         # also the kd-tree search radius: the main cost
    min_points: 5
    min_fragment_points: 3        # smaller pieces may still join a neighbour in the fragment merge
    max_points: 25000
    merge_gap_m: 0.05             # conditional: merge long clusters this much farther apart than tol
    merge_min_extent_m: 1.2       # ... when both are at least this long in x or y
    fragment_gap_m: 1.0           # merge pieces of one car (roof, bonnet, slivers) this close; 0 = off
    fragment_radial_deg: 20.0     # ... also tall slivers whose gap runs along the line of sight
    fragment_stacked_gap_m: 1.5   # ... and a rear or front below its cabin's face, this far behind; 0 = off
    wheel_max_width_m: 0.08       # a low piece this thin is a bicycle wheel: the rider's pieces join it; 0 = off
    threads: 0                    # conditional: neighbour-search workers; 0 = every hardware thread
  classify:
    min_score: 0.15
    max_footprint_m: 8.0
    top_cut_margin_m: 0.03        # drop clusters reaching the top of the view (poles, trunks, walls); 0 = off
    fov_top_deg: 2.0              # elevation of the highest beam
    beam_step_deg: 0.42           # elevation between beams
    car_length_along_sight: true  # ambiguous car views: length along the line of sight
    car_length_by_profile_m: 0.15 # ... unless the top steps this much more along the other side (bonnet to roof); 0 = off
    car_overlap_min_points: 6     # ... turned the other way when its box, shrunk by
    car_overlap_shrink_m: 0.4     #     car_overlap_shrink_m, holds this many points of other clusters and that one none; 0 = off
    car_min_top_step_m: 0.35      # flat on top over 2.5 m or more: a hedge or wall, not a car; 0 = off
    car_ambiguous_score_factor: 0.6  # score factor of a car view whose heading is a guess; 1 = off
    cyclist_min_depth_step_m: 0.25  # person-sized, torso this far behind the lowest points: a cyclist end on; 0 = off
    cyclist_min_top_step_m: 0.9   # a car face or a person mid-stride whose top steps this much: a cyclist side on; 0 = off
    car_narrow_along_sight_deg: 15  # cyclist-sized, long side this close to the line of sight: no car; 0 = off
    Car: {length_m: [1.2, 6.5], width_m: [0.0, 2.6], height_m: [1.0, 2.3], prior_lwh_m: [4.3, 1.8, 1.55], full_score_points: 150}
    Pedestrian: {length_m: [0.15, 1.1], width_m: [0.0, 0.9], height_m: [1.0, 2.1], prior_lwh_m: [0.7, 0.6, 1.75], full_score_points: 40}
    Cyclist: {length_m: [1.1, 2.2], width_m: [0.0, 1.0], height_m: [1.3, 2.1], prior_lwh_m: [1.8, 0.6, 1.75], full_score_points: 50}
odometry:
  method: gicp                    # gicp | ndt (measured in bench/RESULTS.md)
  min_range_m: 3.0
  max_range_m: 60.0
  ndt_voxel_leaf_m: 1.0           # NDT: every point
  gicp_voxel_leaf_m: 0.6          # GICP: above the ground; coarser grids alias with parking rows
  gicp_ground_margin_m: 0.5       # less high above the scan's ground level is ground, whose rings move with the sensor
  gicp_ground_voxel_leaf_m: 2.0   # the ground at a leaf spanning several rings (0: left out)
  object_margin_m: 0.3            # points on detected objects, or this near them, left out (negative: kept)
  ndt_resolution_m: 3.0
  ndt_step_m: 0.3
  gicp_max_correspondence_m: 1.5
  max_iterations: 30
  epsilon_m: 0.001
  constant_velocity_guess: true
  keyframe_distance_m: 4.0        # register against a keyframe until the sensor moved this far
  keyframe_angle_deg: 10.0        # ... or turned this much (0 and 0: scan to scan)
