"""Shared code of the footpath segmentation tools (scripts/train_segmentation, export_onnx,
evaluate_segmentation and bench/segmentation_bench.py).

Modules:
  data       dataset folders (images/ + masks/), label maps, validation, augmentation
  metrics    pixel accuracy, footpath IoU, precision/recall (per image and overall)
  cvinfer    OpenCV DNN inference with the same pre/post-processing as the C++ Segmenter
  model      the U-Net/ResNet18 (segmentation_models_pytorch) and its checkpoints   [torch]
  onnx_tools export for OpenCV 4.6 DNN and the parity check                         [torch, onnx]
  onnx_weights trainable weights back from an exported ONNX (--init-from M.onnx)  [torch, onnx]

data, metrics and cvinfer need only numpy and cv2, so evaluation runs without torch.
"""

# Normalisation of the network input: RGB in [0, 1], then (v - mean) / std. Must match
# config/segmentation.yaml (the C++ Segmenter's mean/std).
MEAN = (0.485, 0.456, 0.406)
STD = (0.229, 0.224, 0.225)
FOOTPATH_CLASS = 1   # output channel 1 = footpath, 0 = background (launch default footpath_class:=1)
IGNORE = 255         # target value of pixels left out of the loss and the metrics
