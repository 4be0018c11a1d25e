# barn-straight: one BARN trial's baseline, until go-to-goal exists (avoid's
# goal mode): the Jackal drives straight at the goal at 1 m/s. The base's
# safety layer stops it before the first cylinder in its way, so most worlds
# end in a timeout, not a collision. `hibre bench barn` runs it on each world
# (--world) and judges it from the ground truth; the world here is only its
# default.
description: BARN baseline - straight ahead at 1 m/s, the base's safety layer stopping it.
world: barn_0
clock: sim
timeout_s: 100              # BARN's time limit
seed: 1

modules:
  - name: sim
    binary: hibre-sim
    parameters: {camera_rate_hz: 0}    # no camera: nothing here looks
  - name: base
    binary: hibre-base
    parameters: {robot: jackal}
  - name: sick
    binary: hibre-sick

tasks:
  - name: straight-at-the-goal
    module: base
    service: SetVelocity
    args: {v: 1.0, w: 0.0, pan_rate: 0.0, duration_s: 100.0}
    timeout_s: 101

on_exception:
  default: abort

success:
  outcome: reached
  max_collisions: 0
