version: 1
name: paper-fig4
description: >-
  The paper's Fig. 4: the 450 x 360 workspace with static triangles and two moving obstacles,
  a circle and a rectangle, whose paths cross the robot's straight route while it passes.
  The improved field avoids them (before, during and after the avoidance) and reaches the goal.
workspace: {bounds: [[0, 0], [450, 360]]}
time_step: 0.1
robot: {start: [30, 30], goal: [420, 330], radius: 0}
planner: {preset: paper}
obstacles:
  - {shape: triangle, vertices: [[60, 200], [120, 200], [90, 250]]}
  - {shape: triangle, vertices: [[230, 60], [290, 60], [260, 110]]}
  - {shape: triangle, vertices: [[300, 300], [350, 290], [320, 345]]}
  - {shape: triangle, vertices: [[110, 290], [160, 280], [130, 340]]}
  - shape: circle
    name: moving-circle
    center: [186, 300]
    radius: 15
    motion: {kind: linear, velocity: [0, -15], bounce: true}
  - shape: rectangle
    name: moving-rectangle
    center: [430, 240]
    size: [30, 20]
    motion: {kind: waypoints, points: [[430, 240], [250, 240]], speed: 7.5, mode: pingpong}
