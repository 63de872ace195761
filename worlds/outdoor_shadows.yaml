# Sunny, low sun: buildings and trees cast shadows across the path.
name: outdoor_shadows
description: path partly covered by building and tree shadows
kind: outdoor
ground: lawn
sun: {azimuth: -75, elevation: 30, intensity: 1.0, shadows: true}   # low sun behind the buildings
start: {x: 0, y: 0, yaw: 0}
goal: {forward: 28, left: 0}
surfaces:
  - {material: concrete, path: [[-3, 0], [32, 0]], width: 1.8}
obstacles:
  - {type: box, pos: [6, -7], size: [8, 4, 8], material: building}
  - {type: box, pos: [22, -8], size: [6, 5, 10], material: building}
  - {type: tree, pos: [12, -3], radius: 0.25, height: 6}
  - {type: tree, pos: [15, -3.5], radius: 0.25, height: 6}
  - {type: tree, pos: [27, -3], radius: 0.25, height: 5}
pedestrians:
  - {waypoints: [[14, 4], [14, -2.5]], speed: 1.0, delay: 3}
