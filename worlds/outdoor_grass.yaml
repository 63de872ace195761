# A concrete footpath bordered by lawn, with a bend: the LiDAR alone sees nothing to stop it
# cutting across the lawn at the bend. A pedestrian crosses the path in front of the robot.
name: outdoor_grass
description: concrete path bordered by lawn, one bend
kind: outdoor
ground: lawn
sun: {azimuth: 140, elevation: 55}
start: {x: 0, y: 0, yaw: 0}
goal: {forward: 26, left: 8}
route: [[0, 0], [12, 0], [18, 4], [26, 8]]
surfaces:
  - {material: concrete, path: [[-3, 0], [12, 0], [18, 4], [30, 10]], width: 1.6}
obstacles:
  - {type: tree, pos: [6, 5], radius: 0.2, height: 5}
  - {type: tree, pos: [15, -4], radius: 0.25, height: 6}
  - {type: tree, pos: [24, 13], radius: 0.2, height: 5}
  - {type: box, pos: [9, -2.2], size: [1.6, 0.5, 0.45], material: wood}   # a bench on the lawn
  - {type: plant, pos: [20, 1.5], radius: 0.4, height: 0.7}
pedestrians:
  - {waypoints: [[8, -5], [8, 5]], speed: 1.1, delay: 2}
