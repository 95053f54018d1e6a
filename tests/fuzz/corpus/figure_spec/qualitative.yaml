# Qualitative figure: three frames of one simulated sequence in bird's-eye view (tracklets
# coloured by confidence, 1/2/3-sigma prediction ellipses, trails, ground truth, points)
# and the chase view of the last frame, one row across a two-column page.
# The data comes from the commands in docs/figures.md ("Example data"); then
#   mot3d figure examples/figures/qualitative.yaml --output output/figures/qualitative
page: {width: 17.8cm, height: 5.4cm, dpi: 300, font_pt: 7, columns: 4, letters: true, legend: true}
datasets:
  sim:
    points: ../../output/figures/data/velodyne
    tracks: ../../output/figures/states
    gt: ../../output/figures/data/label_02
    calib: ../../output/figures/data/calib
    poses: ../../output/figures/data/poses
    sequence: "0000"
panels:
  - {frame: 30, view: bev, title: "t = 3.0 s", camera: {half_height_m: 24, ahead_m: 14},
     layers: [points, tracks, labels, ellipses, trails, ground_truth, grid, ego]}
  - {frame: 45, view: bev, title: "t = 4.5 s", camera: {half_height_m: 24, ahead_m: 14},
     layers: [points, tracks, labels, ellipses, trails, ground_truth, grid, ego]}
  - {frame: 60, view: bev, title: "t = 6.0 s", camera: {half_height_m: 24, ahead_m: 14},
     layers: [points, tracks, labels, ellipses, trails, ground_truth, grid, ego]}
  - {frame: 60, view: chase, title: "chase view, t = 6.0 s",
     layers: [points, tracks, labels, ellipses, ground_truth, grid, ego]}
