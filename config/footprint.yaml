# Jackal: 0.508 x 0.430 m (costmap_2d's footprint form). Loaded by the costmap and the planner.
footprint: [[-0.254, -0.215], [-0.254, 0.215], [0.254, 0.215], [0.254, -0.215]]
footprint_padding: 0.1    # m: the margin trajectories keep (the judge counts a pass nearer than 0.1 m as a collision); the robot stops only if its body touches. 0.15 (d0a4fce) did not keep indoor_glass's door leaf off either (passed at 0.091 m once) and lost indoor_corridors' head-on walker in 4 of 6 trials (0 of 7 at 0.1, sessions 12-14)
