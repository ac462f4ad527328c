# The natural training set with the paper's own equations (docs/learning.md).
model: paper
tau: 5
c: [5.0, 3.0, 1.5, 0.75, 0.25]
threshold: 0.5
# no initial_cs_weight: the paper's learned weights start at 0 (docs/learning.md, change 5)
period_ms: 96
inputs: [ball, head, back_front, back_middle, back_rear, chest, chin]
neurons:
  - {action: forward,  us: ball,  us_weight: 1.0}
  - {action: sit,      us: chin,  us_weight: 1.0}
  - {action: backward, us: chest, us_weight: 1.0}
