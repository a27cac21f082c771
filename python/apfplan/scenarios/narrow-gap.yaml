version: 1
name: narrow-gap
description: >-
  Two walls leave a gap of three robot diameters on the straight route.
workspace: {bounds: [[0, 0], [100, 60]]}
robot: {start: [10, 30], goal: [90, 30], radius: 1.5}
obstacles:
  - {shape: rectangle, name: wall-low, center: [50, 12.75], size: [6, 25.5]}
  - {shape: rectangle, name: wall-high, center: [50, 47.25], size: [6, 25.5]}
