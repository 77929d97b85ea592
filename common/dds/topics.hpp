#pragma once
// The one table of omniteam's DDS topics: name, IDL type, the domains that carry it, and QoS.
//
// deploy/dds/omniteam_profiles.xml holds a data_writer and a data_reader profile per topic, named
// after the topic; the typed writers and readers take their QoS from those profiles and refuse to
// start when a profile disagrees with this table (see qos.hpp), and test_dds_roundtrip checks the
// file against the table. So the XML can add tuning (memory policies, resource limits), but the
// semantics below are the ones in force.
//
// The QoS choices (DESIGN §3), with the reasons:
// - camera/image is the one topic with large samples (0.9 MB); its writers need a participant
//   with a large shared-memory segment (participant.hpp), the others do not pay for one.
// - Sensor and derived streams (camera/image, vision/features, robot/odometry, robot/status,
//   world/model, team/intent): best effort, volatile, keep last 1. Each sample supersedes the
//   previous one within a 20 ms cycle; a retransmitted old sample is worth less than the next one.
// - robot/drive: reliable, volatile, keep last 1, deadline 100 ms. Reliable so that a single lost
//   command (e.g. the kick) is repeated; keep last 1 so that a retransmission never delivers a
//   command older than the newest; the deadline (five 20 ms cycles) lets the robot server's
//   watchdog learn from DDS that commands stopped. Offered (writer) and requested (reader) deadline
//   are equal, which DDS accepts as compatible.
// - referee/state: reliable, transient local, keep last 1: a robot that starts late still gets
//   the current game state from the writer's history.
// - team/mates: best effort, volatile, keep last 1 per (team, robot) key, lifespan 1 s: stale team
//   mate data disappears by itself when a robot goes silent.
// - sim/tick: reliable, transient local, keep last 1: lockstep must not lose a tick, and a process
//   that (re)joins the simulation learns the current tick at once.
// - camera/sim_features (robot domain), sim/sensing (field domain, one instance per robot): the
//   simulated camera. Reliable keep last 1: in lockstep a lost frame stalls a tick until the
//   timeout, and the newest frame is the only one worth having.
// - sim/boards: reliable, transient local, keep last 1 per robot: a robot server started at any
//   time finds its emulated board's pty.
// - sim/truth: reliable, keep last 100: experiment tools compute metrics from every tick; the
//   depth lets a briefly slow tool catch up without the simulator ever waiting for it.
// - arbiter/call: reliable, transient local, keep last 32: the arbiter's calls come in bursts
//   (STOP, a set piece, START within a few ticks), every one must reach the test referee box in
//   order, and a box started after the arbiter still gets the recent ones (it sends each seq once).
// - sim/control: reliable, volatile, keep last 16: placements only matter to the running simulator.
// - arbiter/report: reliable, transient local, keep last 1: the latest match statistics win; a
//   tool that starts late sees them at once.
// - system/health: reliable, transient local, keep last 1 per (team, robot, process) key. Reports
//   are rare (about 1 Hz) and each one matters to a monitor (e.g. the last error before a crash),
//   so reliability costs nothing here; keep last 1 means a slow monitor never blocks a service;
//   transient local lets a monitor started late see every process's latest report at once.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "dds/domains.hpp"

namespace omni::dds {

/// Every topic of the stack.
enum class TopicId : std::uint8_t {
  CameraImage,
  VisionFeatures,
  Odometry,
  RobotStatus,
  DriveCommand,
  WorldModel,
  TeamIntent,
  TeamMates,
  RefereeState,
  SimTick,
  Health,
  CameraSimFeatures,
  SimSensing,
  SimBoards,
  SimTruth,
  ArbiterCall,
  SimControl,
  MatchReport,
};
inline constexpr std::size_t kTopicCount = 18;

enum class Reliability : std::uint8_t { BestEffort, Reliable };
enum class Durability : std::uint8_t { Volatile, TransientLocal };

/// The QoS that define a topic's behaviour. History is always keep-last; depth counts per instance.
struct TopicQos {
  Reliability reliability = Reliability::BestEffort;
  Durability durability = Durability::Volatile;
  int history_depth = 1;
  std::optional<std::chrono::milliseconds> deadline;  ///< none: infinite
  std::optional<std::chrono::milliseconds> lifespan;  ///< none: infinite
};

/// Bit set of the domain kinds that carry a topic.
enum DomainMask : std::uint8_t {
  kOnRobot = 1U << 0U,
  kOnTeam = 1U << 1U,
  kOnField = 1U << 2U,
};

/// One row of the table.
struct TopicSpec {
  TopicId id;
  std::string_view name;       ///< DDS topic name, also the name of its XML profiles
  std::string_view type_name;  ///< the IDL type's registered name
  std::uint8_t domains;        ///< DomainMask bits
  TopicQos qos;
  /// Samples of about a megabyte: the writer's participant needs the large shared-memory
  /// segment of participantProfile(kind, true) (participant.hpp).
  bool large_samples = false;
};

/// All topics, in TopicId order.
std::span<const TopicSpec> topicTable();
/// The row of one topic.
const TopicSpec& topicSpec(TopicId id);
/// The row with this DDS topic name, or nullptr.
const TopicSpec* findTopic(std::string_view name);
/// Whether domains of this kind carry the topic.
bool carriedOn(const TopicSpec& spec, DomainKind kind);

}  // namespace omni::dds
