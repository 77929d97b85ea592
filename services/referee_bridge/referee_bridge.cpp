#include "referee_bridge/referee_bridge.hpp"

#include <utility>
#include <variant>

#include "referee_bridge/referee_state.hpp"

namespace omni::referee_bridge {

RefereeBridge::RefereeBridge(const BridgeSettings& settings, frame::HealthStats& health)
    : protocol_(settings.protocol),
      health_(health),
      legacy_(settings.legacy_cyan_slot),
      keeper_(settings.team_slot, settings.team_id) {}

msg::RefereeState RefereeBridge::current() const { return toRefereeState(keeper_.state()); }

void RefereeBridge::reject(std::string_view counter, std::string problem, BridgeOutput& out) {
  health_.count(frame::kInvalidMessages);
  health_.count(counter);
  out.problems.push_back(std::move(problem));
}

void RefereeBridge::onMessage(const RefboxMessage& message, std::int64_t now_ns,
                              BridgeOutput& out) {
  const std::uint64_t dropped_before = keeper_.penaltiesDropped();
  switch (keeper_.apply(message, now_ns)) {
    case Applied::Changed:
      health_.count(kCommandsCounter);
      out.states.push_back(current());
      break;
    case Applied::OwnIdSet:
      out.notes.push_back("welcomed as " + printable(keeper_.ownTeamId()));
      break;
    case Applied::NoTarget:
      break;
  }
  if (const std::uint64_t n = keeper_.penaltiesDropped() - dropped_before; n > 0) {
    health_.count(kPenaltiesDroppedCounter, n);
    out.problems.push_back("penalty table full: a card or repair was not recorded");
  }
}

void RefereeBridge::onFrame(const std::string& frame, std::int64_t now_ns, BridgeOutput& out) {
  ParseResult result = parseJsonCommand(frame);
  if (const auto* message = std::get_if<RefboxMessage>(&result)) {
    onMessage(*message, now_ns, out);
  } else if (std::holds_alternative<Ignored>(result)) {
    health_.count(kIgnoredCounter);
  } else {
    ParseFailure& f = std::get<ParseFailure>(result);
    const std::string_view counter = f.error == ParseError::Junk      ? kJunkCounter
                                     : f.error == ParseError::Unknown ? kUnknownCounter
                                                                      : kMalformedCounter;
    reject(counter, std::move(f.detail), out);
  }
}

BridgeOutput RefereeBridge::onBytes(std::string_view bytes, std::int64_t now_ns) {
  BridgeOutput out;
  if (protocol_ == Protocol::Legacy) {
    for (const LegacyEvent& e : legacy_.feed(bytes)) {
      switch (e.kind) {
        case LegacyEvent::Kind::Message:
          onMessage(e.message, now_ns, out);
          break;
        case LegacyEvent::Kind::Echo:
          out.reply.push_back('*');
          break;
        case LegacyEvent::Kind::Unknown:
          reject(kUnknownCounter,
                 "unknown legacy command " +
                     printable(std::string_view(reinterpret_cast<const char*>(&e.byte), 1)),
                 out);
          break;
      }
    }
    return out;
  }
  const std::uint64_t oversize_before = assembler_.oversize();
  assembler_.feed(bytes);
  if (const std::uint64_t n = assembler_.oversize() - oversize_before; n > 0) {
    health_.count(frame::kInvalidMessages, n);
    health_.count(kOversizeCounter, n);
    out.problems.push_back("discarded more than 100000 bytes without a NUL");
  }
  while (auto frame = assembler_.next()) onFrame(*frame, now_ns, out);
  return out;
}

BridgeOutput RefereeBridge::onConnected(std::int64_t now_ns) {
  assembler_.clear();
  legacy_.clear();
  if (++connections_ > 1) health_.count(kReconnectsCounter);
  keeper_.onConnected(now_ns);
  BridgeOutput out;
  out.states.push_back(current());
  return out;
}

BridgeOutput RefereeBridge::onDisconnected(std::int64_t now_ns) {
  assembler_.clear();
  legacy_.clear();
  keeper_.onDisconnected(now_ns);
  BridgeOutput out;
  out.states.push_back(current());
  return out;
}

}  // namespace omni::referee_bridge
