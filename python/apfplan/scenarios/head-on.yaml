version: 1
name: head-on
description: >-
  A disc comes straight at the robot along its route.
workspace: {bounds: [[0, 0], [100, 60]]}
time_step: 0.1
robot: {start: [10, 30], goal: [90, 30], radius: 1}
obstacles:
  - shape: circle
    name: oncoming
    center: [80, 30]
    radius: 4
    motion: {kind: linear, velocity: [-2, 0], bounce: false}
