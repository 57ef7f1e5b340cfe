# A block on a table in front of the PUMA 560, for data/programs/pick.srps.
# Read by srps::modeling::loadScene (modeling/world/scene_description.hpp); the format is in
# docs/simulation.md. Lengths in metres, angles in degrees (rpy: R = Rz(yaw) Ry(pitch) Rx(roll)),
# paths relative to this file. World z is up; the world frame is the robot base (the shoulder).

robot:
  description: ../robots/puma560.yaml
  hand: ../robots/hand.yaml
  base: {translation: [0.0, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}

# The table top is 300 mm below the shoulder: pick.srps's frame 'table' is its corner
# (500, -150, -300) mm.
support:
  name: table
  box:
    pose: {translation: [0.65, 0.0, -0.32], rpy: [0.0, 0.0, 0.0]}
    size: [0.5, 0.8, 0.04]

obstacles:
  - name: back_wall
    pose: {translation: [0.95, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}
    box: {size: [0.02, 0.8, 0.6]}

objects:
  # pick.srps's frame 'block': 100 mm along the table frame's x, a quarter turn about z.
  - name: block
    box: {size: [0.05, 0.05, 0.1]}     # stands on its frame's origin
    pose: {translation: [0.6, -0.15, -0.3], rpy: [0.0, 0.0, 90.0]}
    mu: 0.8
    mass: 0.2
    stiffness: 2000.0                    # Kc, N/m^0.5
    damping: 50.0                        # Bc, N s/m^1.5
    touchable: all

cameras: []
