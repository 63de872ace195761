// Test-only nodelets that prove zero-copy inside a manager.
//
// A message published as a boost::shared_ptr reaches a subscriber in the same process as that
// very object. One published by value is serialized, and the receiving subscription builds a new
// message with its factory. The probe subscribes with a factory that remembers what it built, so
// a received message it built itself was copied. The probe subscribes every topic before anything
// else in the manager does (the chain's nodelets subscribe lazily, after the probe asks for their
// outputs), so its factory is the one the subscription uses.
//
// ByValueRelay republishes a topic by value: the negative control that shows the probe can fail.
#include <map>
#include <mutex>
#include <set>

#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <pluginlib/class_list_macros.hpp>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/String.h>

namespace footpath_nav {
namespace test {

class ZeroCopyProbeNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    std::vector<std::string> images, clouds, scans;
    pnh.getParam("image_topics", images);
    pnh.getParam("cloud_topics", clouds);
    pnh.getParam("scan_topics", scans);
    // Upstream first, so the probe is each topic's first subscriber (see above).
    for (const auto& t : images) watch<sensor_msgs::Image>(t);
    for (const auto& t : clouds) watch<sensor_msgs::PointCloud2>(t);
    for (const auto& t : scans) watch<sensor_msgs::LaserScan>(t);
    report_pub_ = pnh.advertise<std_msgs::String>("report", 10, true);
    timer_ = getNodeHandle().createWallTimer(ros::WallDuration(0.2), &ZeroCopyProbeNodelet::report, this);
  }

  template <class M>
  void watch(const std::string& topic) {
    const std::string resolved = getNodeHandle().resolveName(topic);
    counts_[resolved];  // reported from the start, so the test knows the probe is subscribed
    boost::function<boost::shared_ptr<M>()> factory = [this]() {
      std::lock_guard<std::mutex> lock(mutex_);
      M* raw = new M;
      built_.insert(raw);
      return boost::shared_ptr<M>(raw, [this](M* p) {
        std::lock_guard<std::mutex> lock(mutex_);
        built_.erase(p);
        delete p;
      });
    };
    boost::function<void(const boost::shared_ptr<const M>&)> callback =
        [this, resolved](const boost::shared_ptr<const M>& msg) {
          std::lock_guard<std::mutex> lock(mutex_);
          auto& c = counts_[resolved];
          (built_.count(msg.get()) ? c.second : c.first)++;
        };
    ros::SubscribeOptions options;
    options.initByFullCallbackType<const boost::shared_ptr<const M>&>(resolved, 10, callback, factory);
    subs_.push_back(getNodeHandle().subscribe(options));
  }

  // One line per topic: "<topic> zero_copy=<n> serialized=<m>".
  void report(const ros::WallTimerEvent&) {
    std_msgs::String out;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (const auto& kv : counts_)
        out.data += kv.first + " zero_copy=" + std::to_string(kv.second.first) +
                    " serialized=" + std::to_string(kv.second.second) + "\n";
    }
    report_pub_.publish(out);
  }

  std::vector<ros::Subscriber> subs_;
  ros::Publisher report_pub_;
  ros::WallTimer timer_;
  std::mutex mutex_;
  std::set<const void*> built_;
  std::map<std::string, std::pair<unsigned, unsigned>> counts_;
};

class ByValueRelayNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    pub_ = nh.advertise<sensor_msgs::Image>("relay_out", 10);
    sub_ = nh.subscribe<sensor_msgs::Image>("relay_in", 10, [this](const sensor_msgs::ImageConstPtr& msg) {
      pub_.publish(*msg);  // by value: what the probe must catch
    });
  }
  ros::Publisher pub_;
  ros::Subscriber sub_;
};

}  // namespace test
}  // namespace footpath_nav

PLUGINLIB_EXPORT_CLASS(footpath_nav::test::ZeroCopyProbeNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(footpath_nav::test::ByValueRelayNodelet, nodelet::Nodelet)
