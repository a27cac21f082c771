version: 1
name: office-map
description: A ROS map_server map (office.yaml + office.pgm, 5 cm cells) with a moving visitor; the map's extent is the workspace
robot: {start: [0.5, 0.6], goal: [8.5, 6.2], radius: 0.2}
map: {file: office.yaml}
time_step: 0.1
obstacles:
  - {shape: circle, name: visitor, center: [6.0, 3.4], radius: 0.25, motion: {kind: linear, velocity: [-0.3, 0.0]}}
