# barn-servo: one BARN trial, go-to-goal then the visual servo (issue 10):
# hibre-avoid's GotoGoal drives through the obstacle field to 7 m ahead (just
# past the grid, whose last column is 6.5 m ahead of the start) then 8 m, the tracker
# takes the 4-dot plate that `hibre bench barn` puts 1.5 m behind the goal,
# and the servo (GotoObject, with the mu-blend of pancomp's q^rep while AVOID
# is active) brings the robot to the view of the plate from the goal. The
# camera is on: about 3 MB of log per simulated second. Run it through
# `hibre bench barn --mission barn-servo`: its world files carry the plate and
# the Jackal; sim/worlds/barn_0.yaml, the default below, has neither.
description: BARN - go-to-goal with AVOID, then the visual servo with the blend to the plate behind the goal.
world: barn_0
clock: sim
timeout_s: 100
seed: 1

modules:
  - name: sim
    binary: hibre-sim
  - name: base
    binary: hibre-base
    parameters: {robot: jackal}
  - name: sick
    binary: hibre-sick
  - name: avoid
    binary: hibre-avoid
    # plan: the free-space memory and A* over it choose the way (modules/avoid/README.md)
    parameters: {robot: jackal, plan: true}
  - name: tracker
    binary: hibre-tracker
  - name: pancomp
    binary: hibre-pancomp
    parameters: {robot: jackal}
  - name: servo
    binary: hibre-servo
    parameters: {robot: jackal}

tasks:
  - name: go-to-goal
    module: avoid
    service: GotoGoal
    args: {x: 7.0, y: 0.0, timeout_s: 90.0}
    timeout_s: 91
  # Goal mode arrives with whatever heading the last gap gave; one more metre
  # along the line turns the camera (pan 0) to the plate.
  - name: face-the-plate
    module: avoid
    service: GotoGoal
    args: {x: 8.0, y: 0.0, timeout_s: 10.0}
    timeout_s: 11
  - name: track-target
    module: tracker
    service: Track
    args: {n_dots: 4, threshold: 0, timeout_s: 3.0}
    timeout_s: 4
  - name: go-to-object
    module: servo
    service: GotoObject
    args:
      # The plate's 0.6 m square seen from the goal: the camera 1.37 m from it
      # (1.5 m less the camera's 0.13 m ahead of the centre), centred.
      s_star_px: [[189, 109], [451, 109], [451, 371], [189, 371]]
      z_star: 1.37
      depth: desired
      solver: svd
      gain_shape: diagonal
      gain_u: {kind: exponential, beta: 2.0, gamma: 10.0, delta: 0.05}
      gain_v: {kind: exponential, beta: 0.5, gamma: 10.0, delta: 0.1}
      tolerance_px: 4.0
      timeout_s: 60
    timeout_s: 61

on_exception:
  default: abort

success:
  outcome: reached
  max_collisions: 0
