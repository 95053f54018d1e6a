# Results figure: the CLEAR MOT curves over recall and HOTA over alpha of our tracker, and
# per-sequence HOTA bars against a baseline (the ablation without the local association
# stage, `mot3d track --global-only`), from `mot3d eval --json`.
# The data comes from the commands in docs/figures.md ("Example data"); then
#   mot3d figure examples/figures/results.yaml --output output/figures/results
page: {width: 17.8cm, height: 5.5cm, dpi: 300, font_pt: 7, columns: 3, letters: true}
panels:
  - {plot: recall, title: "CLEAR MOT over recall (Car)", class: car,
     results: [{label: ours, file: ../../output/figures/ours.json}]}
  - {plot: alpha, title: "HOTA over alpha (Car)", class: car,
     results: [{label: ours, file: ../../output/figures/ours.json},
               {label: global-only, file: ../../output/figures/global_only.json}]}
  - {plot: sequences, title: "HOTA per sequence (Car)", class: car, metric: HOTA,
     results: [{label: ours, file: ../../output/figures/ours.json},
               {label: global-only, file: ../../output/figures/global_only.json}]}
