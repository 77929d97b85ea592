#pragma once
// What a match test can see of one robot's stack from outside, for its failure messages: the
// latest system/health of each process (cycles, counters), the drive commands tactics sent
// (all and non-zero), its role and intention changes (team/intent) and the referee state on the
// robot domain. It only listens.

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dds/participant.hpp"
#include "dds/typed.hpp"
#include "msg/drive_commandPubSubTypes.h"
#include "msg/healthPubSubTypes.h"
#include "msg/refereePubSubTypes.h"
#include "msg/team_matePubSubTypes.h"

namespace omni::test {

class RobotProbe {
 public:
  RobotProbe(int team, int robot, int domain_offset);
  /// Takes what arrived since the last call.
  void poll();
  /// One paragraph: drive commands, referee state, each process's cycles and counters.
  std::string describe();
  /// The latest referee/state on the robot domain (as of the last poll()).
  const std::optional<msg::RefereeState>& referee() const { return referee_; }

 private:
  using HealthReader = dds::Reader<msg::Health, msg::HealthPubSubType>;
  using DriveReader = dds::Reader<msg::DriveCommand, msg::DriveCommandPubSubType>;
  using StateReader = dds::Reader<msg::RefereeState, msg::RefereeStatePubSubType>;
  using IntentReader = dds::Reader<msg::TeamIntent, msg::TeamIntentPubSubType>;
  int team_;
  int robot_;
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<HealthReader> health_;
  std::unique_ptr<DriveReader> drive_;
  std::unique_ptr<StateReader> state_;
  std::unique_ptr<IntentReader> intent_;
  std::map<std::string, msg::Health> latest_;
  std::size_t drives_ = 0;
  std::size_t moving_drives_ = 0;
  std::optional<msg::RefereeState> referee_;
  std::optional<msg::TeamIntent> last_intent_;
  std::vector<std::string> intent_changes_;  ///< "t s: role/intention" when either changed
};

}  // namespace omni::test
