<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<!--
  The roadtest messages for ROS 2 nodes. The folder is roadtest_msgs but the
  package is called "roadtest": ROS 2 derives the DDS type name from the
  package name (roadtest/msg/VesselState is "roadtest::msg::dds_::VesselState_"
  on the wire), and the road test's types are registered under exactly those
  names. A package called roadtest_msgs would put
  "roadtest_msgs::msg::dds_::VesselState_" on the wire and match nothing.
  See docs/dds.md, "ROS 2 interop".
-->
<package format="3">
  <name>roadtest</name>
  <version>0.1.0</version>
  <description>
    Messages of the roadtest COLREGS road test (idl/roadtest.idl), wire-compatible with its
    DDS topics. Keyed topics need the keyed variant: -DROADTEST_KEYED=ON, ROS 2 Kilted or
    later (docs/dds.md, "ROS 2 interop").
  </description>
  <maintainer email="roadtest@example.invalid">roadtest</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>

  <exec_depend>rosidl_default_runtime</exec_depend>

  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
