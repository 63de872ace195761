# Corridors of different widths (3.0, 1.8 and 1.2 m).
name: indoor_corridors
description: corridors 3.0, 1.8 and 1.2 m wide
kind: indoor
ground: floor
size: 40
sun: {azimuth: 0, elevation: 70, intensity: 0.5, shadows: false}
start: {x: 0, y: 0, yaw: 0}
goal: {forward: 26, left: 0}
obstacles:
  - {type: wall, from: [-2, 1.5], to: [10, 1.5]}
  - {type: wall, from: [-2, -1.5], to: [10, -1.5]}
  - {type: wall, from: [-2, -1.5], to: [-2, 1.5]}
  - {type: wall, from: [10, 1.5], to: [10, 0.9]}
  - {type: wall, from: [10, -1.5], to: [10, -0.9]}
  - {type: wall, from: [10, 0.9], to: [18, 0.9]}
  - {type: wall, from: [10, -0.9], to: [18, -0.9]}
  - {type: wall, from: [18, 0.9], to: [18, 0.6]}
  - {type: wall, from: [18, -0.9], to: [18, -0.6]}
  - {type: wall, from: [18, 0.6], to: [29, 0.6]}
  - {type: wall, from: [18, -0.6], to: [29, -0.6]}
  - {type: box, pos: [5, 1.2], size: [0.5, 0.4, 1.0], material: metal}   # a cabinet against the wall
pedestrians:
  - {waypoints: [[9, 1.0], [2, -1.0]], speed: 1.0, delay: 1}
