# A path made of patches of different materials and appearances.
name: outdoor_materials
description: path of concrete, brick, gravel, asphalt and paving patches
kind: outdoor
ground: lawn
sun: {azimuth: 100, elevation: 50}
start: {x: 0, y: 0, yaw: 0}
goal: {forward: 30, left: 0}
surfaces:
  - {material: concrete, polygon: [[-3, -0.9], [5, -0.9], [5, 0.9], [-3, 0.9]]}
  - {material: brick, polygon: [[5, -0.9], [10, -0.9], [10, 0.9], [5, 0.9]]}
  - {material: gravel, polygon: [[10, -1.0], [15, -1.0], [15, 1.0], [10, 1.0]]}
  - {material: asphalt, polygon: [[15, -0.9], [21, -0.9], [21, 0.9], [15, 0.9]]}
  - {material: paving, polygon: [[21, -0.9], [27, -0.9], [27, 0.9], [21, 0.9]]}
  - {material: concrete, polygon: [[27, -0.9], [33, -0.9], [33, 0.9], [27, 0.9]]}
  - {material: soil, polygon: [[6, 0.9], [9, 0.9], [9, 2.0], [6, 2.0]], name: dirt_patch}
obstacles:
  - {type: tree, pos: [12, 4], radius: 0.2, height: 5}
  - {type: pillar, pos: [18, -1.6], radius: 0.08, height: 1.2, material: metal}   # a lamp post
  - {type: box, pos: [24, 2.2], size: [0.6, 0.6, 1.0], material: metal}         # a bin
pedestrians:
  - {waypoints: [[20, -5], [20, 5]], speed: 1.2, delay: 6}
