#include "robot_probe.hpp"

#include <cmath>
#include <sstream>

#include "dds/domains.hpp"

namespace omni::test {

RobotProbe::RobotProbe(int team, int robot, int domain_offset)
    : team_(team),
      robot_(robot),
      participant_(std::make_unique<dds::Participant>(dds::robotDomain(team, robot, domain_offset))),
      health_(std::make_unique<HealthReader>(*participant_, dds::TopicId::Health)),
      drive_(std::make_unique<DriveReader>(*participant_, dds::TopicId::DriveCommand)),
      state_(std::make_unique<StateReader>(*participant_, dds::TopicId::RefereeState)),
      intent_(std::make_unique<IntentReader>(*participant_, dds::TopicId::TeamIntent)) {}

void RobotProbe::poll() {
  for (msg::Health& h : health_->takeAll()) latest_[h.process()] = std::move(h);
  for (const msg::DriveCommand& d : drive_->takeAll()) {
    ++drives_;
    if (std::abs(d.vx()) + std::abs(d.vy()) + std::abs(d.omega()) > 1e-6) ++moving_drives_;
  }
  for (msg::RefereeState& s : state_->takeAll()) referee_ = std::move(s);
  for (msg::TeamIntent& i : intent_->takeAll()) {
    if (!last_intent_ || last_intent_->role() != i.role() || last_intent_->intention() != i.intention()) {
      std::ostringstream change;
      change << static_cast<double>(i.stamp_ns()) * 1e-9 << " s: role " << static_cast<int>(i.role())
             << " intention " << static_cast<int>(i.intention()) << " target (" << i.target().x()
             << ", " << i.target().y() << ")";
      intent_changes_.push_back(change.str());
    }
    last_intent_ = std::move(i);
  }
}

std::string RobotProbe::describe() {
  poll();
  std::ostringstream out;
  out << "team " << team_ << " robot " << robot_ << ": " << drives_ << " drive commands seen ("
      << moving_drives_ << " not zero); referee state ";
  if (referee_) {
    out << "command " << static_cast<int>(referee_->last_command()) << " counter "
        << referee_->command_counter() << (referee_->connected() ? " connected" : " not connected");
  } else {
    out << "none";
  }
  out << "\n  role/intention changes (idl/team_mate.idl's enums):";
  for (const std::string& change : intent_changes_) out << "\n    " << change;
  for (const auto& [process, h] : latest_) {
    out << "\n  " << process << " at " << static_cast<double>(h.stamp_ns()) * 1e-9
        << " s: cycles " << h.cycle_time().cycles() << ", dropped " << h.dropped_messages()
        << ", invalid " << h.invalid_messages();
    for (const msg::HealthCounter& c : h.counters()) out << ", " << c.name() << " " << c.value();
    if (!h.last_error().empty()) out << ", last error: " << h.last_error();
  }
  return out.str();
}

}  // namespace omni::test
