# BARN world 0 (Perille et al. 2020; grids from ../shared/bench/barn, copied
# in barn/): its cylinders, the containment cylinders behind the start, the
# protocol's start pose and goal. A Pioneer-sized robot, as BARN's Jackal.
name: barn_0
robot:
  preset: pioneer_pan
  start: {x: -2.25, y: 3.0, theta: 1.57, pan: 0.0}
barn:
  grids: barn/barn_grids_300.txt
  world: 0
  containment: true
  height: 1.0
  gray: 90
goal: {position: [-2.25, 13.0], radius: 1.0}
