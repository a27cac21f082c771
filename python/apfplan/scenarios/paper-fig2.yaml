version: 1
name: paper-fig2
description: >-
  The paper's Fig. 2/3 workspace (450 x 360) with rectangles and triangles. The goal sits 20 units below a long block, inside its influence distance: the traditional field stops short of it (goal non-reachable with obstacles nearby) while the goal factor of the improved field lets the robot reach it.
workspace: {bounds: [[0, 0], [450, 360]], walls: false}
robot: {start: [30, 30], goal: [400, 300], radius: 0}
planner: {preset: paper}
obstacles:
  - {shape: triangle, name: funnel-left, vertices: [[186.8, 154.4], [83.1, 177.7], [167.6, 214.6]]}
  - {shape: triangle, name: funnel-right, vertices: [[196.3, 141.4], [186.9, 35.5], [247.8, 104.8]]}
  - {shape: rectangle, name: goal-block, center: [400, 328], size: [80, 16]}
  - {shape: rectangle, center: [330, 120], size: [50, 30], angle: 20}
  - {shape: triangle, vertices: [[80, 250], [140, 250], [110, 300]]}
  - {shape: rectangle, center: [120, 60], size: [40, 30]}
  - {shape: triangle, vertices: [[300, 220], [350, 200], [320, 260]]}
