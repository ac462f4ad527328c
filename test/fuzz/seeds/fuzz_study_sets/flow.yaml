sets:
  natural: {training: natural-training.yaml, finding_us: natural.yaml}
  paper: {training: natural-training-paper.yaml, finding_us: natural.yaml}
start: paper
