# Jackal: 0.508 x 0.430 m (costmap_2d's footprint form). Loaded by the costmap and the planner.
footprint: [[-0.254, -0.215], [-0.254, 0.215], [0.254, 0.215], [0.254, -0.215]]
footprint_padding: 0.05   # m: the margin trajectories keep; the robot stops only if its body touches
