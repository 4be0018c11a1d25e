# barn: one BARN trial with go-to-goal (issue 10): the Jackal drives to the
# protocol's goal with AVOID in goal mode (hibre-avoid's GotoGoal, its wheel
# command read by the base's goal_command input), the base's safety layer
# under it. `hibre bench barn --mission barn` runs it on each world (--world)
# and judges it from the ground truth. The world here is only its default.
#
# The goal, in the odometry frame (which starts at the start pose): BARN's
# start (-2.25, 3.0) facing 1.57 rad, goal (-2.25, 13.0), so 10 m ahead and
# 8 mm to the left (cos(1.57) x 10 m).
#
# Not yet here: the target plate behind the goal and the visual servo with the
# blend once the tracker holds it (the camera is off: its frames would make a
# log of 300 MB per trial).
description: BARN with go-to-goal - AVOID's goal mode to BARN's goal, the base's safety layer under it.
world: barn_0
clock: sim
timeout_s: 100              # BARN's time limit
seed: 1

modules:
  - name: sim
    binary: hibre-sim
    parameters: {camera_rate_hz: 0}
  - name: base
    binary: hibre-base
    parameters: {robot: jackal}
  - name: sick
    binary: hibre-sick
  - name: avoid
    binary: hibre-avoid
    # plan: the free-space memory and A* over it choose the way (modules/avoid/README.md)
    parameters: {robot: jackal, plan: true}

tasks:
  - name: go-to-goal
    module: avoid
    service: GotoGoal
    args: {x: 10.0, y: 0.008, timeout_s: 100.0}
    timeout_s: 101

on_exception:
  default: abort

success:
  outcome: reached
  max_collisions: 0
