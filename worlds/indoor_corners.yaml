# Corners, and a room with tables and chairs with thin legs.
name: indoor_corners
description: L-shaped corridor into a room with tables and chairs
kind: indoor
ground: tiles
size: 40
sun: {azimuth: 0, elevation: 70, intensity: 0.5, shadows: false}
start: {x: 0, y: 0, yaw: 0}
goal: {forward: 14, left: 10}
route: [[0, 0], [8, 0], [8, 5], [14, 10]]
surfaces:
  - {material: carpet, polygon: [[6, 4], [18, 4], [18, 14], [6, 14]], name: room_carpet}
obstacles:
  - {type: wall, from: [-2, 1.2], to: [6.8, 1.2]}
  - {type: wall, from: [-2, -1.2], to: [9.2, -1.2]}
  - {type: wall, from: [-2, -1.2], to: [-2, 1.2]}
  - {type: wall, from: [9.2, -1.2], to: [9.2, 4]}
  - {type: wall, from: [6.8, 1.2], to: [6.8, 4]}
  - {type: wall, from: [6.8, 4], to: [6, 4]}
  - {type: wall, from: [9.2, 4], to: [18, 4]}
  - {type: wall, from: [6, 4], to: [6, 14]}
  - {type: wall, from: [6, 14], to: [18, 14]}
  - {type: wall, from: [18, 4], to: [18, 14]}
  - {type: table, pos: [11, 7.5], size: [1.2, 0.8, 0.75]}
  - {type: chair, pos: [11, 6.7], yaw: 90}
  - {type: chair, pos: [10, 7.5]}
  - {type: table, pos: [15, 8], size: [1.4, 0.8, 0.75], yaw: 30}
  - {type: chair, pos: [15.5, 9.0], yaw: -90}
  - {type: table, pos: [10, 12], size: [1.0, 1.0, 0.72]}
  - {type: chair, pos: [12.5, 11], yaw: 180}
pedestrians:
  - {waypoints: [[16, 6], [9, 11]], speed: 0.9, delay: 10}
