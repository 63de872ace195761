// One perception nodelet as a standalone node (compiled once per nodelet, NODELET_TYPE set by
// CMake): the same code, params and topics, for debugging a stage on its own or running it
// outside a manager. Inside a manager the nodelets pass messages without copies; as nodes they
// are serialized between processes.
#include <nodelet/loader.h>
#include <ros/ros.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, NODE_NAME);
  nodelet::Loader loader(false);  // no load/unload services: this process hosts one nodelet
  nodelet::V_string my_argv(argv + 1, argv + argc);
  if (!loader.load(ros::this_node::getName(), NODELET_TYPE, ros::names::getRemappings(), my_argv)) {
    ROS_FATAL("could not load nodelet %s; is footpath_nav built and sourced?", NODELET_TYPE);
    return 1;
  }
  ros::spin();
  return 0;
}
