# Garden beds around the path and islands of beds in a wide paved square.
name: outdoor_garden
description: path through garden beds and a paved square with bed islands
kind: outdoor
ground: lawn
sun: {azimuth: 200, elevation: 60}
start: {x: 0, y: 0, yaw: 0}
goal: {forward: 28, left: 0}
route: [[0, 0], [10, 0], [16, 1.5], [22, 0], [28, 0]]
surfaces:
  - {material: mulch, polygon: [[-3, 1.0], [9, 1.0], [9, 3.0], [-3, 3.0]], name: bed_left}
  - {material: mulch, polygon: [[-3, -1.0], [9, -1.0], [9, -2.6], [-3, -2.6]], name: bed_right}
  - {material: concrete, path: [[-3, 0], [10, 0]], width: 1.6}
  - {material: paving, polygon: [[10, -6], [22, -6], [22, 6], [10, 6]], name: square}
  - {material: mulch, polygon: [[14, -1.0], [18, -1.5], [18.5, -4], [13.5, -3.5]], name: island_1}
  - {material: mulch, polygon: [[14, 3.5], [17, 3.2], [17.5, 5], [14, 5.2]], name: island_2}
  - {material: concrete, path: [[22, 0], [32, 0]], width: 1.6}
obstacles:
  - {type: plant, pos: [2, 2], radius: 0.4, height: 0.8}
  - {type: plant, pos: [5, 2.2], radius: 0.5, height: 1.0}
  - {type: plant, pos: [3.5, -1.8], radius: 0.35, height: 0.6}
  - {type: plant, pos: [7, -1.9], radius: 0.4, height: 0.5}
  - {type: plant, pos: [16, -2.8], radius: 0.6, height: 1.2}
  - {type: tree, pos: [15.5, 4.3], radius: 0.2, height: 5}
  - {type: box, pos: [12, 5.3], size: [1.6, 0.5, 0.45]}
pedestrians:
  - {waypoints: [[19, -5], [19, 5]], speed: 1.0, delay: 4}
  - {waypoints: [[30, 0.5], [12, 0.5]], speed: 1.3, delay: 0}
