version: 1
name: symmetric-pair
description: >-
  Two discs placed symmetrically about the start-goal line leave a gap the robot fits
  through, but their summed repulsion balances the attraction in front of it: the
  traditional field oscillates there.
workspace: {bounds: [[0, 0], [100, 60]]}
robot: {start: [10, 30], goal: [90, 30], radius: 1}
obstacles:
  - {shape: circle, name: upper, center: [50, 37], radius: 5}
  - {shape: circle, name: lower, center: [50, 23], radius: 5}
