# The behaviour sets a study brain installs at run time (klopfdog brain --study-sets,
# docs/study.md). While training, the back buttons are the CS, so the natural set's
# sit is triggered by the chin; while the person searches for each US it is the back.
sets:
  natural:
    training: natural-training.yaml
    finding_us: natural.yaml
  unnatural:
    training: unnatural.yaml
    finding_us: unnatural.yaml
start: natural
