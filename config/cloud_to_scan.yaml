# footpath_nav/CloudToScan (pointcloud_to_laserscan's parameters). The launch file sets
# target_frame and the height band.
transform_tolerance: 0.01
angle_min: -0.8          # the D435 colour camera sees about +-35 deg; a little margin
angle_max: 0.8
angle_increment: 0.00872664626   # 0.5 deg
scan_time: 0.1           # camera at 10 Hz
range_min: 0.1
use_inf: true
inf_epsilon: 1.0
concurrency_level: 1
