model: klopf1988
tau: 5
c: [5.0, 3.0, 1.5, 0.75, 0.25]
treshold: 0.5
inputs: [ball, back_front]
neurons:
  - {action: forward, us: ball, us_weight: 1.0}
