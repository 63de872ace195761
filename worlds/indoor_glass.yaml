# A corridor with glass walls and a frameless glass door: the LiDAR sees only the walls' frames,
# and nothing at all of the door leaf that stands half closed across the corridor (the paper's
# LiDAR-only failure); the camera sees the glass.
name: indoor_glass
description: corridor with glass walls and a half-closed frameless glass door
kind: indoor
ground: floor
size: 40
sun: {azimuth: 0, elevation: 70, intensity: 0.5, shadows: false}
start: {x: 0, y: 0, yaw: 0}
goal: {forward: 24, left: 0}
obstacles:
  - {type: wall, from: [-2, 1.4], to: [6, 1.4]}
  - {type: wall, from: [-2, -1.4], to: [27, -1.4]}
  - {type: wall, from: [-2, -1.4], to: [-2, 1.4]}
  - {type: glass, from: [6.1, 1.4], to: [14, 1.4]}        # glass wall on the left
  - {type: glass, from: [14.1, 1.4], to: [15.0, 1.4]}
  - {type: wall, from: [15.1, 1.4], to: [27, 1.4]}
  - {type: glass, from: [18, -1.35], to: [18, 0.15], frame: false}  # door leaf, half closed, frameless
  - {type: glass, from: [18.05, 1.33], to: [18.85, 1.33], frame: false}  # its partner, open against the wall
  - {type: wall, from: [6.1, 6], to: [14, 6]}             # the room behind the glass wall
  - {type: wall, from: [6.1, 1.45], to: [6.1, 6]}
  - {type: wall, from: [14, 1.45], to: [14, 6]}
  - {type: table, pos: [10, 3.5], size: [1.4, 0.8, 0.75]}
pedestrians:
  - {waypoints: [[22, -0.9], [22, 0.9]], speed: 0.8, delay: 5, pause: 5}  # paces, standing 5 s at each wall
