version: 1
name: u-trap
description: >-
  A U-shaped (concave) obstacle opens toward the start: the straight route leads into its
  pocket, where attraction and repulsion balance. A genuine local minimum that the
  paper-literal virtual target cannot escape.
workspace: {bounds: [[0, 0], [100, 80]]}
robot: {start: [10, 40], goal: [90, 40], radius: 1}
obstacles:
  - shape: polygon
    name: cup
    vertices: [[45, 20], [66, 20], [66, 60], [45, 60], [45, 54], [60, 54], [60, 26], [45, 26]]
