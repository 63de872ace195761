<library path="lib/libfootpath_nav_test_nodelets">
  <class name="footpath_nav/ZeroCopyProbe" type="footpath_nav::test::ZeroCopyProbeNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Test-only: counts, per topic, messages that arrived as the publisher's shared_ptr (zero-copy) and ones that were serialized.</description>
  </class>
  <class name="footpath_nav/ByValueRelay" type="footpath_nav::test::ByValueRelayNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Test-only: republishes an image by value, the negative control for ZeroCopyProbe.</description>
  </class>
</library>
