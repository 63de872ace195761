// Splits a pixel-registered organized cloud by a footpath mask: points of background pixels are
// the obstacle cloud (the paper's P_obstacle), points of footpath pixels feed clearing later.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "footpath_nav/perception/ground_ray_fill.h"
#include "footpath_nav/perception/ground_seam_bridge.h"
#include "footpath_nav/perception/point_cloud_view.h"

namespace footpath_nav {

class MaskCloudSplitter {
 public:
  struct Counts {
    std::size_t obstacle = 0;
    std::size_t footpath = 0;
    std::size_t invalid = 0;  // NaN, inf or all-zero points (those filled included)
    std::size_t filled = 0;  // background pixels without depth put on the ground (in obstacle)
    std::size_t bridged = 0;  // background pixels taken for a seam in the footpath (in footpath)
  };

  // Bytes per output point: packed float32 x, y, z (what the scan and the costmap read).
  static constexpr std::uint32_t kPointStep = 12;

  // Throws std::invalid_argument (with the reason and the fix) unless the cloud is organized and
  // the mask's size is the cloud's times or divided by one integer factor, the same on both axes.
  static void checkSizes(int mask_width, int mask_height, const PointCloudView& cloud);

  // mask: CV_8UC1, nonzero = footpath. Either output may be null when nobody needs it. Outputs
  // are overwritten with kPointStep-byte points. fill (optional): background pixels without depth
  // become obstacle points where their rays meet the ground (ground_ray_fill.h says why). bridge
  // (optional): background seams on the ground between footpath are footpath (ground_seam_bridge.h).
  Counts split(const cv::Mat& mask, const PointCloudView& cloud, std::vector<std::uint8_t>* obstacle,
               std::vector<std::uint8_t>* footpath, const GroundRayFill* fill = nullptr,
               const GroundSeamBridge* bridge = nullptr);

  // The mask pixel that decides cloud pixel `cloud_index` along one axis: the one under the
  // centre of the cloud pixel. Exposed for tests.
  static int maskIndexFor(int cloud_index, int cloud_size, int mask_size) {
    return int((2LL * cloud_index + 1) * mask_size / (2LL * cloud_size));
  }

 private:
  std::vector<int> column_lut_, row_lut_;  // cached per size pair: cloud column/row -> mask
  int lut_mask_w_ = -1, lut_mask_h_ = -1, lut_cloud_w_ = -1, lut_cloud_h_ = -1;
  std::vector<std::uint8_t> bridged_;  // per cloud pixel, reused
};

}  // namespace footpath_nav
