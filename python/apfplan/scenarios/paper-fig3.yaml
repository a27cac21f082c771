version: 1
name: paper-fig3
description: >-
  The paper's Fig. 2/3 workspace (450 x 360). Two triangles form a concave funnel across the straight route with a narrow gap at its apex: the traditional field is trapped and oscillates in front of it (and its goal, beside a block, is not reachable either); the paper's virtual target breaks the balance, pushes the robot through the gap, and the goal factor lets it reach the goal.
workspace: {bounds: [[0, 0], [450, 360]], walls: false}
robot: {start: [30, 30], goal: [400, 300], radius: 0}
planner: {preset: paper}
obstacles:
  - {shape: triangle, name: funnel-left, vertices: [[188.6, 151.9], [84.9, 175.3], [169.4, 212.2]]}
  - {shape: triangle, name: funnel-right, vertices: [[194.5, 143.9], [185.1, 38.0], [246.0, 107.2]]}
  - {shape: rectangle, name: goal-block, center: [400, 328], size: [80, 16]}
  - {shape: rectangle, center: [330, 120], size: [50, 30], angle: 20}
  - {shape: triangle, vertices: [[80, 250], [140, 250], [110, 300]]}
  - {shape: rectangle, center: [120, 60], size: [40, 30]}
  - {shape: triangle, vertices: [[300, 220], [350, 200], [320, 260]]}
