# Three-fingered dextrous hand, read by srps::modeling::loadHandModel
# (modeling/robots/hand_description.hpp). Modelled on the TUB-PC hand of the paper: a palm and
# three identical fingers, each with one abduction and three flexion joints and a hemispherical
# fingertip; link lengths of an anthropomorphic finger.
#
# Units at this edge: lengths in metres, angles in degrees; the loader converts once. Unknown
# keys are errors.
#
# Frames:
#   palm frame   at the centre of the palm's grasping face, z pointing away from the palm (the
#                approach direction); the palm box fills z in [-2 * half_extents.z, 0].
#   mount        flange_T_palm, where the palm sits on the arm's flange (translation m, rpy deg,
#                R = Rz(yaw) Ry(pitch) Rx(roll)).
#   finger base  palm_T_base: z along the straight finger, x the way the finger curls. Joint 0
#                (abduction) turns about x, then the knuckle link along z; joints 1-3 (flexion)
#                turn about y, positive values curling towards x, each followed by its phalanx:
#                base_T_tip = Rx(q0) Tz(l0) Ry(q1) Tz(l1) Ry(q2) Tz(l2) Ry(q3) Tz(l3).
#                The fingertip sphere is centred at the end of the distal phalanx.
#   Here the bases sit on a circle of radius 0.05 m at 0, 120 and 240 degrees, each facing the
#   palm centre (yaw = position angle + 180).
#
# Fields: name; palm.half_extents [m]; tip_radius [m]; phalanx_radius [m] (capsules around the
# links, not larger than the tip); mount; fingers: name (its phalanges are the SRPS segments
# <name>.1 .. <name>.3), base, lengths [knuckle, proximal, middle, distal] m,
# limits [[min, max] x 4] deg (abduction, then the three flexions).

name: three-fingered hand (TUB-PC-like)
palm:
  half_extents: [0.065, 0.065, 0.015]
tip_radius: 0.012
phalanx_radius: 0.009
mount:
  translation: [0.0, 0.0, 0.03]
  rpy: [0.0, 0.0, 0.0]
fingers:
  - name: F1
    base: {translation: [0.05, 0.0, 0.0], rpy: [0.0, 0.0, 180.0]}
    lengths: [0.0164, 0.054, 0.0384, 0.0387]
    limits: [[-32.7, 32.7], [-17.2, 97.4], [-17.2, 97.4], [-17.2, 97.4]]
  - name: F2
    base: {translation: [-0.025, 0.0433013, 0.0], rpy: [0.0, 0.0, 300.0]}
    lengths: [0.0164, 0.054, 0.0384, 0.0387]
    limits: [[-32.7, 32.7], [-17.2, 97.4], [-17.2, 97.4], [-17.2, 97.4]]
  - name: F3
    base: {translation: [-0.025, -0.0433013, 0.0], rpy: [0.0, 0.0, 60.0]}
    lengths: [0.0164, 0.054, 0.0384, 0.0387]
    limits: [[-32.7, 32.7], [-17.2, 97.4], [-17.2, 97.4], [-17.2, 97.4]]
