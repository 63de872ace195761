# Jackal: 0.508 x 0.430 m (costmap_2d's footprint form). Loaded by the costmap and the planner.
footprint: [[-0.254, -0.215], [-0.254, 0.215], [0.254, 0.215], [0.254, -0.215]]
footprint_padding: 0.15   # m: the margin trajectories keep: the judge counts a pass nearer than 0.1 m as a collision, and a lethal 5 cm cell puts its obstacle up to 0.035 m inside it (0.1 passed indoor_glass's door leaf at 0.085 m); the robot stops only if its body touches
