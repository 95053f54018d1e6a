# Style of the side-by-side figure: tracks coloured by identity, every track labelled.
tracks:
  color_by: identity
  labels: all
