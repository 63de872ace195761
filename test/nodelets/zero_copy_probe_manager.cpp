// A nodelet manager for the tests that proves zero-copy inside it (test/rostest/perception_chain.test).
//
// A message published as a boost::shared_ptr reaches a subscriber in the same process as that
// very object. One published by value is serialized, and the receiving subscription builds a new
// message with its factory. The probe subscribes with a factory that remembers what it built, so
// a received message it built itself was copied. The probe subscribes every topic before the
// manager offers its load services (the chain's nodelets subscribe lazily, after the probe asks for
// their outputs), so its factory is the one the subscription uses.
//
// ByValueRelay republishes a topic by value: the negative control that shows the probe can fail.
// Both live in this executable, not in a plugin, so that nothing test-only is installed or exported.
#include <map>
#include <mutex>
#include <set>

#include <nodelet/loader.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/String.h>

namespace footpath_nav {
namespace test {

// Params ~image_topics, ~cloud_topics, ~scan_topics; reports on /zero_copy_probe/report.
class ZeroCopyProbe {
 public:
  explicit ZeroCopyProbe(ros::NodeHandle pnh) {
    std::vector<std::string> images, clouds, scans;
    pnh.getParam("image_topics", images);
    pnh.getParam("cloud_topics", clouds);
    pnh.getParam("scan_topics", scans);
    // Upstream first, so the probe is each topic's first subscriber (see above).
    for (const auto& t : images) watch<sensor_msgs::Image>(t);
    for (const auto& t : clouds) watch<sensor_msgs::PointCloud2>(t);
    for (const auto& t : scans) watch<sensor_msgs::LaserScan>(t);
    report_pub_ = nh_.advertise<std_msgs::String>("/zero_copy_probe/report", 10, true);
    timer_ = nh_.createWallTimer(ros::WallDuration(0.2), &ZeroCopyProbe::report, this);
  }

 private:
  template <class M>
  void watch(const std::string& topic) {
    const std::string resolved = nh_.resolveName(topic);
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
    subs_.push_back(nh_.subscribe(options));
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

  ros::NodeHandle nh_;
  std::vector<ros::Subscriber> subs_;
  ros::Publisher report_pub_;
  ros::WallTimer timer_;
  std::mutex mutex_;
  std::set<const void*> built_;
  std::map<std::string, std::pair<unsigned, unsigned>> counts_;
};

// Republishes ~relay_in on ~relay_out by value.
class ByValueRelay {
 public:
  explicit ByValueRelay(ros::NodeHandle pnh) {
    std::string in, out;
    pnh.param<std::string>("relay_in", in, "relay_in");
    pnh.param<std::string>("relay_out", out, "relay_out");
    ros::NodeHandle nh;
    pub_ = nh.advertise<sensor_msgs::Image>(out, 10);
    sub_ = nh.subscribe<sensor_msgs::Image>(in, 10, [this](const sensor_msgs::ImageConstPtr& msg) {
      pub_.publish(*msg);  // by value: what the probe must catch
    });
  }

 private:
  ros::Publisher pub_;
  ros::Subscriber sub_;
};

}  // namespace test
}  // namespace footpath_nav

int main(int argc, char** argv) {
  ros::init(argc, argv, "perception_manager");
  ros::NodeHandle pnh("~");
  footpath_nav::test::ZeroCopyProbe probe(pnh);  // first: see above
  footpath_nav::test::ByValueRelay relay(pnh);
  nodelet::Loader manager(true);  // the load_nodelet / unload_nodelet / list services, as `nodelet manager`
  ros::spin();
  return 0;
}
