version: 1
name: crossing
description: >-
  One fast disc crosses the straight route at the moment the robot arrives there.
workspace: {bounds: [[0, 0], [100, 60]]}
time_step: 0.05
robot: {start: [10, 30], goal: [90, 30], radius: 1}
obstacles:
  - shape: circle
    name: crosser
    center: [50, 54]
    radius: 4
    motion: {kind: linear, velocity: [0, -4.66], bounce: true}
