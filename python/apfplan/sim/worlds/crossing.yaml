# A diff-drive robot crosses a 12 m × 10 m room from west to east while ten ORCA (`rvo`)
# agents cross its route north–south in both directions; three static polygons stand
# beside the route. apfplan.sim.irsim drives the robot; examples/08_irsim.py and
# benchmarks/bench_irsim.py run it (the robot's `behavior` here is what IR-SIM's own
# comparison uses when apfplan does not drive).
world:
  height: 10
  width: 12
  step_time: 0.1
  sample_time: 0.1
  offset: [0, 0]
  collision_mode: 'stop'
  control_mode: 'auto'

robot:
  - kinematics: {name: 'diff'}
    shape: {name: 'circle', radius: 0.2}
    state: [1, 5, 0]
    goal: [11, 5, 0]
    vel_max: [1.0, 1.5]
    vel_min: [-1.0, -1.5]
    acce: [1.0, 4.0]
    goal_threshold: 0.1
    behavior: {name: 'dash'}
    sensors:
      - name: 'lidar2d'
        range_min: 0
        range_max: 5
        angle_range: 6.28
        number: 360

obstacle:
  - number: 10
    distribution: {name: 'manual'}
    kinematics: {name: 'omni'}
    shape: {name: 'circle', radius: 0.2}
    behavior: {name: 'rvo', vxmax: 0.5, vymax: 0.5, factor: 1.0}
    vel_max: [0.5, 0.5]
    state: [[4.5, 1.5, 0], [5.3, 2.5, 0], [6.1, 1.0, 0], [6.9, 2.0, 0], [7.7, 3.0, 0],
            [4.9, 8.5, 0], [5.7, 7.5, 0], [6.5, 9.0, 0], [7.3, 8.0, 0], [8.1, 7.0, 0]]
    goal: [[4.5, 9.0, 0], [5.3, 9.0, 0], [6.1, 9.0, 0], [6.9, 9.0, 0], [7.7, 9.0, 0],
           [4.9, 1.0, 0], [5.7, 1.0, 0], [6.5, 1.0, 0], [7.3, 1.0, 0], [8.1, 1.0, 0]]
  - shape: {name: 'polygon', vertices: [[2.6, 5.5], [3.4, 5.5], [3.4, 6.5], [2.6, 6.5]]}
    state: [0, 0, 0]
  - shape: {name: 'polygon', vertices: [[9.2, 3.4], [10.0, 3.4], [10.0, 4.4], [9.2, 4.4]]}
    state: [0, 0, 0]
  - shape: {name: 'polygon', vertices: [[3.6, 2.6], [4.4, 2.6], [4.0, 3.6]]}
    state: [0, 0, 0]
