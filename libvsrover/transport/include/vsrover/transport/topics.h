// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// Topic names and the QoS of each topic (docs/topics.md has the table).
///
/// Names are ROS 2 names: the relative name "cmd_vel" in namespace "rover" is the ROS 2 topic
/// /rover/cmd_vel, which rmw_cyclonedds puts on the DDS topic "rt/rover/cmd_vel". The default
/// namespace is empty (/cmd_vel -> "rt/cmd_vel").
#pragma once

#include <string>
#include <string_view>

#include "vsrover/transport/qos.h"

namespace vsr::transport {

/// Relative topic names.
namespace topic {
inline constexpr std::string_view kCmdVel = "cmd_vel";            ///< geometry_msgs/Twist
inline constexpr std::string_view kDriveState = "drive/state";    ///< vsrover_msgs/DriveState
inline constexpr std::string_view kHeadCommand = "head/command";  ///< sensor_msgs/JointState
inline constexpr std::string_view kHeadJointStates =
    "head/joint_states";                                        ///< sensor_msgs/JointState
inline constexpr std::string_view kHeadStatus = "head/status";  ///< vsrover_msgs/HeadStatus
inline constexpr std::string_view kLeftImage = "camera/left/image_raw";    ///< sensor_msgs/Image
inline constexpr std::string_view kRightImage = "camera/right/image_raw";  ///< sensor_msgs/Image
inline constexpr std::string_view kLeftInfo =
    "camera/left/camera_info";  ///< sensor_msgs/CameraInfo
inline constexpr std::string_view kRightInfo =
    "camera/right/camera_info";                      ///< sensor_msgs/CameraInfo
inline constexpr std::string_view kClock = "clock";  ///< rosgraph_msgs/Clock
inline constexpr std::string_view kImu = "imu";      ///< sensor_msgs/Imu
inline constexpr std::string_view kDesignation =
    "vsrover/designation";  ///< vsrover_msgs/Designation
inline constexpr std::string_view kServoStatus =
    "vsrover/servo/status";                          ///< vsrover_msgs/ServoStatus
inline constexpr std::string_view kTruth = "truth";  ///< vsrover_msgs/SimTruth
/// sensor_msgs/Image: an on-board sequence's panorama frames (sequence_channel.h).
inline constexpr std::string_view kSequencePanorama = "vsrover/sequence/panorama";
/// vsrover_msgs/Parameters: an on-board sequence's report, YAML (sequence_channel.h).
inline constexpr std::string_view kSequenceReport = "vsrover/sequence/report";
}  // namespace topic

/// Joint names of the head in sensor_msgs/JointState.
inline constexpr std::string_view kPanJoint = "pan";
inline constexpr std::string_view kTiltJoint = "tilt";

/// Checks a ROS 2 namespace without its leading slash: empty, or words of [A-Za-z0-9_] separated
/// by single '/', not starting with a digit. \throws vsr::InvalidArgument naming it.
void validateNamespace(std::string_view ns);

/// The DDS topic name of \p relative in namespace \p ns: "rt/" + ns + "/" + relative.
/// \throws vsr::InvalidArgument for a bad namespace.
[[nodiscard]] std::string topicName(std::string_view ns, std::string_view relative);

/// Parameter sets for process \p node (e.g. "drive"): "rt/<ns>/vsrover/<node>/parameters".
[[nodiscard]] std::string parametersTopic(std::string_view ns, std::string_view node);
/// Answers of \p node: "rt/<ns>/vsrover/<node>/parameter_status".
[[nodiscard]] std::string parameterStatusTopic(std::string_view ns, std::string_view node);

/// Commands (cmd_vel, head/command), writer side: reliable, volatile, keep-last 1, deadline
/// \p deadline (2-3 command periods) and liveliness manual-by-topic with the same lease.
[[nodiscard]] QosProfile commandWriterQos(double deadline);
/// Commands, reader side: reliable, volatile, keep-last 1; liveliness automatic with an
/// infinite lease (accepts every writer's liveliness); deadline \p deadline when
/// \p requireDeadline (only writers that promise to command at least that often match), none
/// otherwise (any ROS 2 publisher matches; the device's own watchdog still applies).
[[nodiscard]] QosProfile commandReaderQos(double deadline, bool requireDeadline);
/// Device state (drive/state, head/joint_states, truth): reliable, volatile, keep-last 1.
[[nodiscard]] QosProfile stateQos();
/// Device state with a keep-last history of \p depth: for an observer (a launcher, a test) that
/// must see every state change, not only the latest. \throws vsr::InvalidArgument outside 1-1000.
[[nodiscard]] QosProfile stateQos(int depth);
/// Sensor streams (camera images, imu, clock): best-effort, volatile, keep-last 1.
[[nodiscard]] QosProfile sensorQos();
/// Latched values (camera_info, head/status, parameters, parameter_status, designation):
/// reliable, transient-local, keep-last 1: a late joiner gets the latest at once.
[[nodiscard]] QosProfile latchedQos();

}  // namespace vsr::transport
