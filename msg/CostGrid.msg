# The Costmap's cells as costmap_2d holds them, exact (nav_msgs/OccupancyGrid's 0-100 scale is
# lossy): 0 free, 1-252 falling with the distance to an obstacle, 253 inscribed, 254 lethal,
# 255 unknown.
Header header              # frame_id: the Costmap's global_frame
nav_msgs/MapMetaData info  # cell (0, 0) has its lower-left corner at info.origin; rows along x
uint8[] data               # info.width * info.height cells, row-major as OccupancyGrid's
