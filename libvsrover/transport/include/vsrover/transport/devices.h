// SPDX-License-Identifier: GPL-2.0-or-later
/// \file
/// The rest of the controller side: clocks, the attitude sensor over DDS, and DdsDevices, which
/// builds every client from one participant and hands out robot::Devices for a controller.
///
/// \code
///   vsr::transport::Participant participant;
///   vsr::transport::DdsDevices rover(participant, {.useSimTime = true});
///   if (!rover.waitForServers(5.0)) ... // says which device is missing
///   vsr::robot::Devices devices = rover.devices();   // what the control layer takes
/// \endcode
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "vsrover/robot/interfaces.h"
#include "vsrover/transport/camera.h"
#include "vsrover/transport/drive.h"
#include "vsrover/transport/entity.h"
#include "vsrover/transport/head.h"
#include "vsrover/transport/messages.h"
#include "vsrover/transport/participant.h"

namespace vsr::transport {

/// The realtime clock (seconds since the epoch): the stamps of real devices, as ROS 2 uses.
class SystemClock : public robot::Clock {
 public:
  [[nodiscard]] double now() const override { return realtimeNow(); }
};

/// Simulated time from rosgraph_msgs/Clock on `clock` (published by vsr-world), like a ROS 2
/// node with use_sim_time. Before the first sample now() returns 0. Thread-safe.
class DdsClock : public robot::Clock {
 public:
  explicit DdsClock(const Participant& participant, std::string_view ns = "");
  [[nodiscard]] double now() const override;
  /// Whether a clock sample arrived.
  [[nodiscard]] bool running() const;
  /// Waits until a clock sample arrived.
  bool waitForClock(double timeoutSeconds) const;

 private:
  void poll() const;
  Topic<ClockMsg> topic_;
  Reader<ClockMsg> reader_;
  mutable std::mutex mutex_;
  mutable std::optional<double> latest_;
};

/// Chassis attitude from sensor_msgs/Imu on `imu` (roll and pitch from the orientation, rates
/// from angular_velocity). Thread-safe.
class DdsAttitudeSensor : public robot::AttitudeSensor {
 public:
  explicit DdsAttitudeSensor(const Participant& participant, std::string_view ns = "");
  [[nodiscard]] std::optional<robot::Attitude> attitude() const override;

 private:
  Topic<ImuMsg> topic_;
  Reader<ImuMsg> reader_;
  mutable std::mutex mutex_;
  mutable std::optional<robot::Attitude> latest_;
};

/// Roll and pitch (rad) of a unit quaternion (x, y, z, w) with the body's x forward, y left,
/// z up: roll positive right side down, pitch positive nose up (robot::Attitude's convention).
void rollPitchFromQuaternion(double x, double y, double z, double w, double& roll, double& pitch);
/// The inverse for yaw 0 (used by vsr-world to publish attitude).
void quaternionFromRollPitchYaw(double roll, double pitch, double yaw, double& x, double& y,
                                double& z, double& w);

/// Options of DdsDevices.
struct DdsDevicesOptions {
  std::string ns;  ///< Namespace of the device topics. Default empty.
  bool useSimTime =
      false;  ///< Clock from `clock` in the namespace (vsr-world) instead of the system clock.
  bool attitude = false;         ///< Also read `imu` (vsr-world publishes it). Default false.
  double commandDeadline = 0.3;  ///< Offered by the command writers (s, 0.01 .. 10). Default 0.3.
  /// \throws vsr::InvalidArgument naming the field.
  void validate() const;
};

/// Every controller-side client, from one participant.
class DdsDevices {
 public:
  DdsDevices(const Participant& participant, const DdsDevicesOptions& options = {});
  /// The devices for a controller (pointers into this object).
  [[nodiscard]] robot::Devices devices();
  /// Waits until the drive, head and camera servers (and the clock with useSimTime) are there.
  /// Returns an empty string when all are, else the names of those missing.
  [[nodiscard]] std::string waitForServers(double timeoutSeconds) const;
  DdsDriveBase& drive() { return drive_; }
  DdsPanTilt& head() { return head_; }
  DdsStereoCamera& camera() { return camera_; }
  robot::Clock& clock() { return *clock_; }

 private:
  DdsDevicesOptions options_;
  DdsDriveBase drive_;
  DdsPanTilt head_;
  DdsStereoCamera camera_;
  std::unique_ptr<robot::Clock> clock_;
  DdsClock* simClock_ = nullptr;
  std::unique_ptr<DdsAttitudeSensor> attitude_;
};

}  // namespace vsr::transport
