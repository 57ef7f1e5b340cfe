# A YCB mustard bottle on a cluttered table in front of the PUMA 560, and a shelf to stand it on,
# for data/programs/pick_place_ycb.srps. Read by srps::modeling::loadScene; the format is in
# docs/simulation.md. Lengths in metres, angles in degrees, paths relative to this file: the
# bottle's mesh is the shared data set's (../shared/data beside the repository), not a copy.
# World z is up; the world frame is the robot base (the shoulder). The table top is at z = -0.3.

robot:
  description: ../robots/puma560.yaml
  hand: ../robots/hand.yaml

support:
  name: table
  box:
    pose: {translation: [0.65, 0.0, -0.32], rpy: [0.0, 0.0, 0.0]}
    size: [0.6, 1.2, 0.04]

obstacles:
  # Above the table between the arm's start (straight up) and the bottle: the straight joint
  # motion to the bottle passes through it.
  - name: lamp_arm
    pose: {translation: [0.35, 0.0, 0.5], rpy: [0.0, 0.0, 0.0]}
    box: {size: [0.04, 0.5, 0.04]}
  - name: back_wall
    pose: {translation: [1.0, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}
    box: {size: [0.02, 1.2, 0.6]}
  # The shelf: a board on two posts, its top 150 mm above the table.
  - name: shelf
    pose: {translation: [0.6, -0.42, -0.17], rpy: [0.0, 0.0, 0.0]}
    box: {size: [0.26, 0.22, 0.02]}
  - name: shelf_post_front
    pose: {translation: [0.49, -0.42, -0.24], rpy: [0.0, 0.0, 0.0]}
    box: {size: [0.02, 0.2, 0.12]}
  - name: shelf_post_back
    pose: {translation: [0.71, -0.42, -0.24], rpy: [0.0, 0.0, 0.0]}
    box: {size: [0.02, 0.2, 0.12]}
  # Clutter on the table round the bottle, 20 cm or more from it.
  - name: cup
    pose: {translation: [0.78, 0.16, -0.25], rpy: [0.0, 0.0, 0.0]}
    cylinder: {radius: 0.04, length: 0.1}
  - name: tea_box
    pose: {translation: [0.45, 0.32, -0.26], rpy: [0.0, 0.0, 30.0]}
    box: {size: [0.08, 0.08, 0.08]}
  - name: soda_can
    pose: {translation: [0.82, 0.36, -0.24], rpy: [0.0, 0.0, 0.0]}
    cylinder: {radius: 0.033, length: 0.12}
  - name: book
    pose: {translation: [0.62, 0.45, -0.28], rpy: [0.0, 0.0, 15.0]}
    box: {size: [0.2, 0.15, 0.04]}
  - name: wine_bottle
    pose: {translation: [0.9, 0.05, -0.16], rpy: [0.0, 0.0, 0.0]}
    cylinder: {radius: 0.035, length: 0.28}
  - name: tray
    pose: {translation: [0.42, -0.16, -0.29], rpy: [0.0, 0.0, 0.0]}
    box: {size: [0.18, 0.1, 0.02]}
  - name: stapler
    pose: {translation: [0.4, 0.16, -0.28], rpy: [0.0, 0.0, -20.0]}
    box: {size: [0.15, 0.04, 0.04]}

objects:
  # Standing on the table: the mesh's lowest point (z = -0.083973 in its frame) on the top, its
  # footprint centred at (0.62, 0.0).
  - name: mustard
    mesh: ../../../shared/data/ycb_meshes/YcbMustardBottle.obj
    pose: {translation: [0.614686, 0.007587, -0.216027], rpy: [0.0, 0.0, 0.0]}
    mu: 0.5
    mass: 0.603                      # the YCB set's published mass
    stiffness: 2000.0
    damping: 50.0
    touchable: all
    orientation_constraint: {axis: [0, 0, 1], max_angle: 15}   # upright while held

cameras: []
