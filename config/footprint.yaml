# Jackal: 0.508 x 0.430 m (costmap_2d's footprint form). Loaded by the costmap and the planner.
footprint: [[-0.254, -0.215], [-0.254, 0.215], [0.254, 0.215], [0.254, -0.215]]
footprint_padding: 0.1    # m: the margin trajectories keep (a trial counts a pass nearer than 0.1 m as a collision); the robot stops only if its body touches; a wider one (0.15 m) lost indoor_corridors' head-on walker more often and still did not keep indoor_glass's door leaf off
