# PUMA 560 arm, read by srps::modeling::loadDhChain (modeling/robots/robot_description.hpp).
#
# Kinematics: standard (distal) Denavit–Hartenberg parameters as in Corke's Robotics Toolbox
# (mdl_puma560), without the pedestal. Frame i sits at the distal end of link i and
#     link_{i-1}_T_link_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i),   theta_i = q_i + offset_i
# (modified/Craig DH puts a and alpha of the previous link first; this file does not).
# With these values, q = 0 puts the flange at (a2 + a3, -d3, d4) = (0.4521, -0.15005, 0.4318) m
# with the base orientation; frames 4, 5 and 6 share one origin, the wrist centre.
#
# Units at this edge: lengths in metres, angles (alpha, offset, limits, rpy) in degrees; the
# loader converts to radians once. Unknown keys are errors.
#
# Fields:
#   convention  must be standard_dh
#   base        world_T_base: translation [x, y, z] m, rpy [roll, pitch, yaw] deg with
#               R = Rz(yaw) Ry(pitch) Rx(roll) (fixed axes, as in URDF); identity when absent
#   tool        flange_T_tool, same form; identity when absent
#   joints      from the base outwards: name (optional), type (revolute, the only kind),
#               a [m], alpha [deg], d [m], offset [deg, default 0], limits [min, max] deg
#   collision   link_radii: one capsule radius [m] per joint. Link i is covered by capsules
#               around its DH offsets: d_i along z_{i-1}, then a_i along x_i (links with
#               a = d = 0 have none). Default 0.05 m each when the section is absent.

convention: standard_dh

# No pedestal: the base frame is frame 0 of the DH table, at the shoulder height of the
# toolbox model. A scene moves it by overriding world_T_base.
base:
  translation: [0.0, 0.0, 0.0]
  rpy: [0.0, 0.0, 0.0]

# The bare flange; the hand's mounting is described with the hand.
tool:
  translation: [0.0, 0.0, 0.0]
  rpy: [0.0, 0.0, 0.0]

joints:
  - {name: waist,      type: revolute, a: 0.0,    alpha:  90.0, d: 0.0,     offset: 0.0, limits: [-160.0, 160.0]}
  - {name: shoulder,   type: revolute, a: 0.4318, alpha:   0.0, d: 0.0,     offset: 0.0, limits: [ -45.0, 225.0]}
  - {name: elbow,      type: revolute, a: 0.0203, alpha: -90.0, d: 0.15005, offset: 0.0, limits: [-225.0,  45.0]}
  - {name: wrist_roll, type: revolute, a: 0.0,    alpha:  90.0, d: 0.4318,  offset: 0.0, limits: [-110.0, 170.0]}
  - {name: wrist_bend, type: revolute, a: 0.0,    alpha: -90.0, d: 0.0,     offset: 0.0, limits: [-100.0, 100.0]}
  - {name: flange,     type: revolute, a: 0.0,    alpha:   0.0, d: 0.0,     offset: 0.0, limits: [-266.0, 266.0]}

# Capsules around the DH segments: the upper arm (a2), the elbow offset (d3, a3) and the
# forearm (d4) carry the radii of the real links; links 1, 5 and 6 have no DH length and so no
# capsule of their own (the wrist is the forearm capsule's round end, the hand sits on the flange).
collision:
  link_radii: [0.08, 0.075, 0.06, 0.045, 0.04, 0.04]
