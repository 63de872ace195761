# footpath_nav/CloudToScan (pointcloud_to_laserscan's parameters). The launch file sets
# target_frame and the height band.
transform_tolerance: 0.01
# Inside the colour camera's view at every range (D435: 69 deg HFOV; ground points near the
# image's bottom corners reach +-0.67 rad in base_link, far ones +-0.58): a beam outside the view
# has no points, so with use_inf it would read +inf and clear marks the camera saw earlier.
angle_min: -0.54692725846   # -0.8 + 29 beams: the 0.5 deg grid the tests were drawn on
angle_max: 0.54692725846
angle_increment: 0.00872664626   # 0.5 deg
scan_time: 0.1           # camera at 10 Hz
range_min: 0.1
use_inf: true
inf_epsilon: 1.0
concurrency_level: 1
