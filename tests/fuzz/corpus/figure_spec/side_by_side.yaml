# Side-by-side figure: the default tracker (`ground`) against the paper's own code
# (`seed`) on the same frames of the simulated crosswalk, with the ground truth; tracks
# coloured by identity, so an identity switch shows as a colour change. Built from a
# fresh clone by one command (it makes its data first):
#   examples/figures/side_by_side.sh build
page: {width: 17.8cm, height: 6.0cm, dpi: 300, font_pt: 7, columns: 4, letters: true, legend: true}
datasets:
  ground:
    points: ../../output/figures/crosswalk/data/velodyne
    tracks: ../../output/figures/crosswalk/ground
    gt: ../../output/figures/crosswalk/data/label_02
    calib: ../../output/figures/crosswalk/data/calib
    poses: ../../output/figures/crosswalk/data/poses
    sequence: "0000"
    style: identity.yaml
  seed:
    points: ../../output/figures/crosswalk/data/velodyne
    tracks: ../../output/figures/crosswalk/seed
    gt: ../../output/figures/crosswalk/data/label_02
    calib: ../../output/figures/crosswalk/data/calib
    poses: ../../output/figures/crosswalk/data/poses
    sequence: "0000"
    style: identity.yaml
panels:
  - {frame: 40, dataset: ground, view: bev, title: "ground, t = 4.0 s", camera: {half_height_m: 14, ahead_m: 12},
     layers: [points, tracks, labels, trails, ground_truth, grid, ego]}
  - {frame: 40, dataset: seed, view: bev, title: "seed, t = 4.0 s", camera: {half_height_m: 14, ahead_m: 12},
     layers: [points, tracks, labels, trails, ground_truth, grid, ego]}
  - {frame: 60, dataset: ground, view: bev, title: "ground, t = 6.0 s", camera: {half_height_m: 14, ahead_m: 12},
     layers: [points, tracks, labels, trails, ground_truth, grid, ego]}
  - {frame: 60, dataset: seed, view: bev, title: "seed, t = 6.0 s", camera: {half_height_m: 14, ahead_m: 12},
     layers: [points, tracks, labels, trails, ground_truth, grid, ego]}
