version: 1
name: gnron
description: >-
  Goal non-reachable with obstacles nearby: the goal sits just beside a block, inside its
  influence distance, so the traditional field stops short of it.
workspace: {bounds: [[0, 0], [100, 60]]}
robot: {start: [10, 30], goal: [80, 30], radius: 0}
obstacles:
  - {shape: rectangle, name: block, center: [86, 30], size: [6, 20]}
