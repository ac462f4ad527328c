# The paper's natural ("like-dog") behaviour set (section 5.2), used while a person
# searches for the US: a pink ball -> forward, the back pressed -> sit, the chest
# covered -> backward. `back` is the stimulus "any back sensor pressed".
model: klopf1988
tau: 5
c: [5.0, 3.0, 1.5, 0.75, 0.25]
threshold: 0.5
initial_cs_weight: 0.1
period_ms: 96
inputs: [ball, head, back, chest, chin]
neurons:
  - {action: forward,  us: ball,  us_weight: 1.0}
  - {action: sit,      us: back,  us_weight: 1.0}
  - {action: backward, us: chest, us_weight: 1.0}
