# A walker (pedestrian) the Costmap tracks, in its WalkerArray's frame at the array's stamp.
int32 id                        # the track's id, the same while it is tracked
geometry_msgs/Point position    # m: its centre (z = 0)
geometry_msgs/Vector3 velocity  # m/s, fitted over the tracker's history; held but at its turns (z = 0)
float64 radius                  # m about the centre, covering its points
geometry_msgs/Point[] turns     # where it is expected to turn back: where it turned before, or a wall on its way
float64 wait                    # s it is expected to stand yet before setting off at `velocity` (0: walking)
float64 turn_wait               # s it is expected to stand at each of its turns
# Uncertainty of the prediction, per axis (standard deviations, from the tracker's fit): its place
# at the stamp may be off by position_sigma; t s on, by hypot(position_sigma, velocity_sigma * t).
float64 position_sigma          # m
float64 velocity_sigma          # m/s
