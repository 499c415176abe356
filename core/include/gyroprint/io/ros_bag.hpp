#pragma once
// Reading gyro recordings from ROS 2 bags: rosbag2 SQLite folders (metadata.yaml + *.db3),
// single .db3 files and MCAP files (.mcap, chunks uncompressed / zstd / lz4).
// Only sensor_msgs/msg/Imu in CDR encoding is decoded; see docs/ros-bags.md.
#include <cstddef>
#include <string>
#include <vector>

#include "gyroprint/io/read_options.hpp"
#include "gyroprint/recording/recording.hpp"

namespace gp {

struct BagTopic {
    std::string name;   // "/imu/data"
    std::string type;   // "sensor_msgs/msg/Imu" ("" when an MCAP channel has no schema)
    std::size_t messages = 0;
};

// Topics of a ROS 2 bag folder (metadata.yaml + *.db3 / *.mcap), a .db3 file or an .mcap
// file, in the order they were first seen; counts summed over all files of the bag.
// Throws InputError naming the file (and byte offset for MCAP) on unreadable input.
std::vector<BagTopic> list_bag_topics(const std::string& path);

// angular_velocity x, y, z of the sensor_msgs/msg/Imu messages on `topic` ("" = the only Imu
// topic of the bag; an error when there are none or several). Timestamps come from
// header.stamp (sec + nanosec; when every stamp is zero the recording time is used and a
// warning is added). Channels "angular_velocity.x/.y/.z" in rad/s (opts.unit overrides the
// declared unit, opts.columns selects channels by name, axis letter or 1-based index),
// sample_rate_hz = 1 / median dt; timestamp problems (backwards, duplicated, gaps under
// GapPolicy::Error) are InputErrors naming the file and message index.
Recording read_bag_recording(const std::string& path, const std::string& topic,
                             const ReadOptions& opts = {});

// True for a folder holding metadata.yaml, a metadata.yaml file, a *.db3 file starting with
// the SQLite header, or any file starting with the MCAP magic. Never throws.
bool looks_like_bag(const std::string& path);

}   // namespace gp
