# The paper's natural behaviour set, as trained in its second phase (section 6.1.2):
# the back buttons are the CS, so "sit" is bound to the chin instead of the back.
model: klopf1988            # or: paper
tau: 5
c: [5.0, 3.0, 1.5, 0.75, 0.25]
threshold: 0.5              # theta of the action-selection unit
initial_cs_weight: 0.1
period_ms: 96               # one brain step = 3 sensor updates; see docs/learning.md
inputs: [ball, head, back_front, back_middle, back_rear, chest, chin]
neurons:
  - {action: forward,  us: ball,  us_weight: 1.0}
  - {action: sit,      us: chin,  us_weight: 1.0}
  - {action: backward, us: chest, us_weight: 1.0}
