#include "refbox.hpp"

#include <algorithm>
#include <sstream>

#include "message_format.hpp"
#include "refbox_commands.hpp"

namespace omni::refbox {
namespace {

constexpr const char* kSideNames[2] = {"A", "B"};

}  // namespace

void Actions::append(Actions&& other) {
  for (Write& w : other.writes) {
    writes.push_back(std::move(w));
  }
  close.insert(close.end(), other.close.begin(), other.close.end());
  for (Note& n : other.notes) {
    notes.push_back(std::move(n));
  }
  worldstates_valid += other.worldstates_valid;
  worldstates_invalid += other.worldstates_invalid;
}

RefBox::RefBox(TeamTable table, RefBoxOptions options)
    : table_(std::move(table)), options_(options) {}

Actions RefBox::onConnect(ConnectionId id, const std::string& address, Millis now) {
  Actions out;
  const std::optional<TeamEntry> team = table_.lookup(address);
  int side = -1;
  for (int s = 0; s < 2 && team; ++s) {
    if (!sides_[s].connection) {
      side = s;
      break;
    }
  }
  if (!team || side < 0) {
    // The real box (Comms.pde clientValidation): RESET to every socket, the new one included,
    // then the new client is stopped.
    ++rejected_;
    const std::string reset = formatMessage({std::string(kReset), "", 0});
    for (const auto& [other, connection] : connections_) {
      (void)connection;
      out.writes.push_back({other, reset});
    }
    out.writes.push_back({id, reset});
    out.close.push_back(id);
    out.notes.push_back({Note::Level::Rejected,
                         "rejected the connection from " + address +
                             (team ? ": both sides are taken" : ": no team in the team table")});
    return out;
  }
  const int other = 1 - side;
  std::string team_id = team->multicast;
  if (sides_[other].connection) {
    const auto it = connections_.find(*sides_[other].connection);
    if (it != connections_.end() && it->second.team_id == team_id) {
      team_id += ":1";
    }
  }
  Connection connection;
  connection.address = address;
  connection.side = side;
  connection.team_id = team_id;
  connection.team_name = team->team;
  connection.welcome_due = now + options_.welcome_delay.value_or(Millis(0));
  connections_.emplace(id, std::move(connection));
  sides_[side] = {id, team_id};
  TeamStats& stats = team_stats_[team_id];
  stats.name = team->team;
  ++stats.connections;
  out.notes.push_back({Note::Level::Info, "accepted " + address + " as team " + team_id + " (" +
                                              team->team + ") on side " + kSideNames[side]});
  return out;
}

Actions RefBox::onData(ConnectionId id, std::string_view bytes) {
  Actions out;
  const auto it = connections_.find(id);
  if (it == connections_.end()) {
    return out;
  }
  TeamStats& stats = team_stats_[it->second.team_id];
  for (const WorldstateVerdict& verdict : it->second.stream.feed(bytes)) {
    if (verdict.ok) {
      ++stats.worldstate_valid;
      ++out.worldstates_valid;
    } else {
      ++stats.worldstate_invalid;
      ++out.worldstates_invalid;
      out.notes.push_back(
          {Note::Level::BadInput, "team " + it->second.team_id + ": " + verdict.reason});
    }
  }
  return out;
}

Actions RefBox::onClosed(ConnectionId id) {
  Actions out;
  const auto it = connections_.find(id);
  if (it == connections_.end()) {
    return out;
  }
  out.notes.push_back({Note::Level::Info, "team " + it->second.team_id + " (" + it->second.address +
                                              ") disconnected"});
  forget(id);
  return out;
}

void RefBox::forget(ConnectionId id) {
  for (Side& side : sides_) {
    if (side.connection == id) {
      side.connection.reset();
    }
  }
  connections_.erase(id);
}

Actions RefBox::poll(Millis now) {
  Actions out;
  if (!options_.welcome_delay) {
    return out;
  }
  for (auto& [id, connection] : connections_) {
    if (!connection.welcomed && connection.welcome_due <= now) {
      connection.welcomed = true;
      out.writes.push_back({id, formatMessage({std::string(kWelcome), connection.team_id, 0})});
      ++team_stats_[connection.team_id].commands_sent;
      out.notes.push_back({Note::Level::Info, "WELCOME " + connection.team_id});
    }
  }
  return out;
}

std::optional<Millis> RefBox::nextDeadline() const {
  std::optional<Millis> next;
  if (!options_.welcome_delay) {
    return next;
  }
  for (const auto& [id, connection] : connections_) {
    (void)id;
    if (!connection.welcomed && (!next || connection.welcome_due < *next)) {
      next = connection.welcome_due;
    }
  }
  return next;
}

RefBox::SendResult RefBox::send(const CommandRequest& request) {
  SendResult result;
  const std::optional<CommandInfo> info = findCommand(request.command);
  if (!info) {
    result.error = "unknown command \"" + request.command + "\"";
    return result;
  }
  if (info->name == kWelcome) {
    result.error = "WELCOME is sent by the box itself";
    return result;
  }
  std::string target;
  if (info->team) {
    switch (request.target.kind) {
      case TargetRef::Kind::None:
        result.error = "\"" + request.command + "\" needs a target team";
        return result;
      case TargetRef::Kind::Raw:
        target = request.target.raw;
        break;
      case TargetRef::Kind::Side: {
        const int s = request.target.side;
        if (s < 0 || s > 1) {
          result.error = "side " + std::to_string(s) + " does not exist";
          return result;
        }
        // A side that never had a team: the real box's id of an unconnected team.
        target = sides_[s].last_id.empty() ? std::string(kUnconnectedTeamId) : sides_[s].last_id;
        break;
      }
    }
  }
  for (const int robot : request.robots) {
    if (robot < kMinRobotId || robot > kMaxRobotId) {
      result.error = "robot id " + std::to_string(robot) + " is outside 1..99";
      return result;
    }
  }
  if (info->robot == RobotId::None && !request.robots.empty()) {
    result.error = "\"" + request.command + "\" carries no robot id";
    return result;
  }
  if (info->robot == RobotId::Required && request.robots.empty()) {
    result.error = "\"" + request.command + "\" needs a robot id";
    return result;
  }
  std::vector<OutgoingCommand> given;
  if (request.robots.empty()) {
    given.push_back({request.command, target, 0});
  } else {
    for (const int robot : request.robots) {
      given.push_back({request.command, target, robot});
    }
  }
  std::vector<OutgoingCommand> now;
  for (const OutgoingCommand& message : given) {
    for (OutgoingCommand& m : hold_back_.submit(message)) {
      now.push_back(std::move(m));
    }
  }
  if (now.empty()) {
    result.held = true;
    result.actions.notes.push_back(
        {Note::Level::Info,
         "holding " + request.command + " " + target + " back until the next game-state change"});
    return result;
  }
  std::vector<std::string> names;
  std::string bytes;
  bool reset = false;
  for (const OutgoingCommand& m : now) {
    names.push_back(m.command);
    bytes += formatMessage(m);
    reset = reset || m.command == kReset;
  }
  result.actions = broadcast(names, std::move(bytes));
  if (reset) {
    for (const auto& [id, connection] : connections_) {
      (void)connection;
      result.actions.close.push_back(id);
    }
    connections_.clear();
    sides_[0] = {};
    sides_[1] = {};
    result.actions.notes.push_back({Note::Level::Info, "RESET: every connection closed"});
  }
  return result;
}

Actions RefBox::broadcast(const std::vector<std::string>& messages, std::string bytes) {
  Actions out;
  for (const auto& [id, connection] : connections_) {
    out.writes.push_back({id, bytes});
    team_stats_[connection.team_id].commands_sent += messages.size();
  }
  broadcast_messages_ += messages.size();
  std::string text = "sent";
  for (const std::string& m : messages) {
    text += " " + (m.empty() ? std::string("\"\"") : m);
  }
  out.notes.push_back({Note::Level::Info, text});
  return out;
}

Actions RefBox::sendRaw(std::string_view text) {
  std::string bytes(text);
  bytes.push_back('\0');
  Actions out;
  for (const auto& [id, connection] : connections_) {
    (void)connection;
    out.writes.push_back({id, bytes});
  }
  ++raw_messages_;
  return out;
}

int RefBox::welcomedTeams() const {
  return static_cast<int>(std::count_if(connections_.begin(), connections_.end(),
                                        [](const auto& entry) { return entry.second.welcomed; }));
}

std::optional<std::string> RefBox::sideId(int side) const {
  if (side < 0 || side > 1 || !sides_[side].connection) {
    return std::nullopt;
  }
  return sides_[side].last_id;
}

nlohmann::json RefBox::stats() const {
  nlohmann::json teams = nlohmann::json::object();
  for (const auto& [id, s] : team_stats_) {
    teams[id] = {{"team", s.name},
                 {"connections", s.connections},
                 {"worldstate_valid", s.worldstate_valid},
                 {"worldstate_invalid", s.worldstate_invalid},
                 {"commands_sent", s.commands_sent}};
  }
  return {{"teams", teams},
          {"connections_rejected", rejected_},
          {"commands_broadcast", broadcast_messages_},
          {"raw_messages", raw_messages_},
          {"held_back", hold_back_.held().size()}};
}

std::string RefBox::statusText() const {
  std::ostringstream out;
  for (int s = 0; s < 2; ++s) {
    out << "side " << kSideNames[s] << ": ";
    if (sides_[s].connection) {
      const Connection& c = connections_.at(*sides_[s].connection);
      out << c.team_id << " (" << c.team_name << ", " << c.address << ")"
          << (c.welcomed ? "" : " waiting for WELCOME");
    } else if (!sides_[s].last_id.empty()) {
      out << "disconnected (was " << sides_[s].last_id << ")";
    } else {
      out << "free";
    }
    out << "\n";
  }
  for (const auto& [id, s] : team_stats_) {
    out << "team " << id << ": worldstate " << s.worldstate_valid << " valid, "
        << s.worldstate_invalid << " invalid; " << s.commands_sent << " commands sent\n";
  }
  out << "held back:";
  for (const OutgoingCommand& m : hold_back_.held()) {
    out << " " << m.command << "(" << m.target << (m.robot ? " " + std::to_string(m.robot) : "")
        << ")";
  }
  out << "\n";
  return out.str();
}

}  // namespace omni::refbox
