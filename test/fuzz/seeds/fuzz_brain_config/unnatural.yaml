# The paper's unnatural behaviour set (section 6.1): a pink ball -> backward, the
# head pressed -> sit, the chest covered -> forward. The back buttons are the CS.
model: klopf1988
tau: 5
c: [5.0, 3.0, 1.5, 0.75, 0.25]
threshold: 0.5
initial_cs_weight: 0.1
period_ms: 96
inputs: [ball, head, back_front, back_middle, back_rear, chest, chin]
neurons:
  - {action: backward, us: ball,  us_weight: 1.0}
  - {action: sit,      us: head,  us_weight: 1.0}
  - {action: forward,  us: chest, us_weight: 1.0}
