# A short world for the tests: a diff-drive robot, two static polygons and two ORCA agents.
world:
  height: 6
  width: 8
  step_time: 0.1
  sample_time: 0.1
  offset: [0, 0]
  collision_mode: 'stop'
  control_mode: 'auto'

robot:
  - kinematics: {name: 'diff'}
    shape: {name: 'circle', radius: 0.2}
    state: [1, 3, 0]
    goal: [7, 3, 0]
    vel_max: [1.0, 1.5]
    vel_min: [-1.0, -1.5]
    acce: [1.0, 4.0]
    behavior: {name: 'dash'}
    sensors:
      - name: 'lidar2d'
        range_min: 0
        range_max: 4
        angle_range: 6.28
        number: 180

obstacle:
  - number: 2
    distribution: {name: 'manual'}
    kinematics: {name: 'omni'}
    shape: {name: 'circle', radius: 0.2}
    behavior: {name: 'rvo', vxmax: 0.4, vymax: 0.4, factor: 1.0}
    vel_max: [0.4, 0.4]
    state: [[4.5, 1.0, 0], [5.5, 5.0, 0]]
    goal: [[4.5, 5.0, 0], [5.5, 1.0, 0]]
  - shape: {name: 'polygon', vertices: [[2.5, 3.5], [3.1, 3.5], [3.1, 4.1], [2.5, 4.1]]}
    state: [0, 0, 0]
  - shape: {name: 'polygon', vertices: [[6.0, 3.6], [6.6, 3.6], [6.3, 4.3]]}
    state: [0, 0, 0]
