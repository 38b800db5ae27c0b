<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<!-- SPDX-License-Identifier: GPL-2.0-or-later -->
<package format="3">
  <name>vsrover_msgs</name>
  <version>0.1.0</version>
  <description>
    vsrover's own messages (drive state, head status, designation, servo status, parameters,
    simulator truth) for ROS 2 nodes that talk to vsrover over Cyclone DDS. vsrover itself does
    not build this package: it compiles the same types from libvsrover/transport/idl.
  </description>
  <maintainer email="maintainers@users.noreply.example">vsrover maintainers</maintainer>
  <license>GPL-2.0-or-later</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <depend>std_msgs</depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>
  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
