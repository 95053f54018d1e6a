# mot3d render style: every key with its default value. Copy, change what you need,
# delete the rest (missing keys keep these defaults), pass with --style FILE.
# Lengths in metres, sizes in pixels, colours [r, g, b] with components 0..255.
view: both              # bev | chase | both (side by side); --view overrides it
background: [18, 18, 24]
ground_z_m: auto        # road height in the scene frame; auto = estimated once per sequence
dpi: auto               # set (e.g. 300): every *_px size is in points (1/72 in) at this DPI; auto = pixels of a 720p frame, scaled with the height

points:
  show: true
  color_by: height      # height | intensity | range | solid
  colormap: greys       # greys (no track colouring uses it) | viridis | rainbow | gray | glasbey
  height_min_m: -0.3    # colour range, height above the ground
  height_max_m: 2.5
  intensity_max: auto   # auto: 1 or 255, guessed from the first cloud
  range_max_m: 60       # colour range for color_by: range
  solid_color: [190, 190, 190]
  size_px: 1.5
  voxel_m: 0            # voxel-grid downsampling leaf (0 = off)
  min_range_m: 0        # crop by horizontal range from the sensor
  max_range_m: 120
  tint_in_boxes: true   # points inside a drawn track take its colour
  tint_strength: 0.85

tracks:
  show: true
  which: all            # all live tracklets | reported (only what the tracker outputs)
  color_by: confidence  # confidence (colormap + colour bar) | identity (stable per track) | class
  colormap: viridis
  line_width_px: 2.5
  low_dash_m: 0.5       # low-confidence tracklets are dashed with this dash length
  heading: true         # line from the box centre through its front face
  labels: high          # none | high | all; placed beside the box, never on another label
  label_fields: [id, class, confidence]  # any of id, class, confidence, speed, in this order
  label_short: false    # "12 Ped 0.93", no units: for small panels (figures use it)
  label_font_px: 13
  trail_frames: 30      # past positions drawn behind each track (0 = none)
  trail_width_px: 1.5

prediction:             # from the state export: the next frame's position and its covariance
  show: true
  sigmas: [1, 2, 3]     # ellipses at these Mahalanobis distances
  line_width_px: 1.5
  fade_per_sigma: 0.3   # each further ellipse mixes this much more background in
  line_to_prediction: true

detections:
  show: true
  color: [150, 150, 150]
  line_width_px: 1.0

ground_truth:
  show: true
  color: [255, 96, 64]
  line_width_px: 1.5

grid:
  show: true
  spacing_m: 10
  extent_m: 100
  color: [46, 46, 58]
  ring_spacing_m: 10    # range rings around the ego (0 = none)
  ring_max_m: 50
  ring_color: [70, 70, 88]
  ring_labels: true

ego:
  show: true
  length_m: 4.5
  width_m: 1.9
  height_m: 1.5
  offset_x_m: -1.2      # car centre relative to the sensor origin
  color: [235, 235, 240]
  opacity: 1.0          # roof fill; < 1 costs a translucency pass per view every frame

bev:                    # bird's-eye view, orthographic, ego forward pointing up
  half_height_m: 35
  ahead_m: 18           # view centre this far ahead of the ego
  rotate_with_ego: true

chase:                  # perspective camera behind and above the ego
  behind_m: 14
  above_m: 10
  look_ahead_m: 16
  view_angle_deg: 55

camera:
  follow: smooth        # smooth (first-order filter on the ego pose) | fixed (first frame's framing)
  smoothing_s: 0.6

hud:
  show: true
  font_px: 15
  color: [235, 235, 235]
  color_bar: true
  legend: true

encode:
  png_compression: 1    # libdeflate level 0..12
  video_codec: libx264
  video_preset: superfast  # x264 preset: ultrafast .. veryslow (faster = larger files)
  video_crf: 20
