# footpath_nav/Segmentation. The launch file sets model, size, class, threshold, backend/target.
mean: [0.485, 0.456, 0.406]   # RGB, ImageNet: what the U-Net was trained with
std: [0.229, 0.224, 0.225]
queue_size: 1                 # drop stale frames rather than lag behind the camera
overlay_alpha: 0.5
overlay_color: [0, 220, 255]   # RGB tint of footpath pixels in footpath/overlay
