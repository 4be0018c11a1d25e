# demo: what `./hibre demo` runs. For now the same mission as
# drive-square.yaml (a test checks that they stay equal); it becomes the
# paper's Fig. 14 mission (follow-wall, turn-corner, go-to-object) later.
description: Drive a 1 m square with timed velocity requests (no sensing in the loop).
world: empty_room           # sim/worlds/empty_room.yaml (start at x = -2.5 m, facing +x)
clock: sim                  # lockstep (the default); `wall` for real time
timeout_s: 60               # the whole mission
seed: 1

modules:
  - name: sim               # the simulator: the robot's hardware and the world
    binary: hibre-sim
  - name: base              # the base driver: velocity limits, watchdog, odometry
    binary: hibre-base
  - name: sick              # the laser driver; not needed to drive, so it may restart
    binary: hibre-sick
    restart: {when: on_failure, max_restarts: 2, initial_delay_s: 0.5}

# A 1 m square, counter-clockwise: four times a side then a quarter turn.
# SetVelocity (lcmtypes/base_velocity_t: v [m/s], w [rad/s], pan_rate [rad/s],
# duration_s [s]) drives at (v, w) and pans at pan_rate for duration_s, then
# stops, and replies DONE.
tasks:
  - name: side-1
    module: base
    service: SetVelocity
    args: {v: 0.25, w: 0.0, pan_rate: 0.0, duration_s: 4.0}        # 1 m straight
    timeout_s: 6
  - name: turn-1
    module: base
    service: SetVelocity
    args: {v: 0.0, w: 0.5, pan_rate: 0.0, duration_s: 3.14159265}  # pi/2 to the left
    timeout_s: 6
  - name: side-2
    module: base
    service: SetVelocity
    args: {v: 0.25, w: 0.0, pan_rate: 0.0, duration_s: 4.0}        # 1 m straight
    timeout_s: 6
  - name: turn-2
    module: base
    service: SetVelocity
    args: {v: 0.0, w: 0.5, pan_rate: 0.0, duration_s: 3.14159265}  # pi/2 to the left
    timeout_s: 6
  - name: side-3
    module: base
    service: SetVelocity
    args: {v: 0.25, w: 0.0, pan_rate: 0.0, duration_s: 4.0}        # 1 m straight
    timeout_s: 6
  - name: turn-3
    module: base
    service: SetVelocity
    args: {v: 0.0, w: 0.5, pan_rate: 0.0, duration_s: 3.14159265}  # pi/2 to the left
    timeout_s: 6
  - name: side-4
    module: base
    service: SetVelocity
    args: {v: 0.25, w: 0.0, pan_rate: 0.0, duration_s: 4.0}        # 1 m straight
    timeout_s: 6
  - name: turn-4
    module: base
    service: SetVelocity
    args: {v: 0.0, w: 0.5, pan_rate: 0.0, duration_s: 3.14159265}  # pi/2 to the left
    timeout_s: 6

on_exception:
  default: abort            # any exception (or timeout) of any task ends the mission

stop: {module: base, service: Stop}   # sent whenever the mission ends

success:
  outcome: reached
  max_collisions: 0
  # Back where it started, by the simulator's ground truth (loose: the base's
  # acceleration limits shorten each segment a little).
  max_final_distance_from_start_m: 0.3
