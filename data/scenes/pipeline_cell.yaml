# A cell for `srps pipeline`: the PUMA 560, a table in front of it, a wall behind the table and a
# little clutter; no objects (the pipeline stands the carved object on the table). Read by
# srps::modeling::loadScene; the format is in docs/simulation.md. Lengths in metres, angles in
# degrees, paths relative to this file. World z is up; the world frame is the robot base (the
# shoulder). The table top is at z = -0.3.

robot:
  description: ../robots/puma560.yaml
  hand: ../robots/hand.yaml

support:
  name: table
  box:
    pose: {translation: [0.65, 0.0, -0.32], rpy: [0.0, 0.0, 0.0]}
    size: [0.6, 1.0, 0.04]

obstacles:
  - name: back_wall
    pose: {translation: [0.97, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}
    box: {size: [0.02, 1.0, 0.6]}
  - name: tool_box
    pose: {translation: [0.8, -0.33, -0.25], rpy: [0.0, 0.0, 20.0]}
    box: {size: [0.12, 0.08, 0.1]}
  - name: bottle
    pose: {translation: [0.85, 0.3, -0.16], rpy: [0.0, 0.0, 0.0]}
    cylinder: {radius: 0.035, length: 0.28}

objects: []
cameras: []
