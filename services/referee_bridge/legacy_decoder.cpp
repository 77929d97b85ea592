#include "referee_bridge/legacy_decoder.hpp"

#include <stdexcept>

namespace omni::referee_bridge {
namespace {

constexpr std::string_view kGreeting = "Welcome";

struct Letter {
  char upper;
  Command command;
};

// Team commands: upper case cyan, lower case magenta.
constexpr Letter kTeamLetters[] = {
    {'K', Command::Kickoff},     {'F', Command::Freekick},   {'G', Command::Goalkick},
    {'T', Command::Throwin},     {'C', Command::Corner},     {'P', Command::Penalty},
    {'A', Command::Goal},        {'D', Command::Subgoal},    {'O', Command::Repair},
    {'I', Command::RepairEnd},   {'Y', Command::YellowCard}, {'R', Command::RedCard},
    {'B', Command::DoubleYellow}};

struct Global {
  char byte;
  Command command;
};

constexpr Global kGlobal[] = {{'S', Command::Stop},
                              {'s', Command::Start},
                              {'N', Command::DropBall},
                              {'L', Command::Park},
                              {'1', Command::FirstHalf},
                              {'2', Command::SecondHalf},
                              {'3', Command::FirstHalfOvertime},
                              {'4', Command::SecondHalfOvertime},
                              {'h', Command::HalfTime},
                              {'e', Command::EndGame},
                              {'z', Command::GameOver},
                              {'Z', Command::Reset},
                              {'W', Command::Welcome}};

bool isSpace(unsigned char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\0';
}

}  // namespace

LegacyDecoder::LegacyDecoder(int cyan_slot) : cyan_slot_(cyan_slot) {
  if (cyan_slot != 0 && cyan_slot != 1) {
    throw std::invalid_argument("LegacyDecoder: cyan_slot must be 0 or 1");
  }
}

LegacyEvent LegacyDecoder::decode(unsigned char byte) const {
  LegacyEvent event;
  event.byte = byte;
  if (byte == '*') {
    event.kind = LegacyEvent::Kind::Echo;
    return event;
  }
  for (const Global& g : kGlobal) {
    if (static_cast<unsigned char>(g.byte) == byte) {
      event.message.command = g.command;
      return event;
    }
  }
  for (const Letter& l : kTeamLetters) {
    const auto upper = static_cast<unsigned char>(l.upper);
    const auto lower = static_cast<unsigned char>(l.upper - 'A' + 'a');
    if (byte == upper || byte == lower) {
      event.message.command = l.command;
      event.message.target_slot = byte == upper ? cyan_slot_ : 1 - cyan_slot_;
      return event;
    }
  }
  event.kind = LegacyEvent::Kind::Unknown;
  return event;
}

std::vector<LegacyEvent> LegacyDecoder::feed(std::string_view bytes) {
  std::vector<LegacyEvent> events;
  for (const char ch : bytes) {
    const auto byte = static_cast<unsigned char>(ch);
    if (greeting_ > 0) {
      if (greeting_ < kGreeting.size() &&
          byte == static_cast<unsigned char>(kGreeting[greeting_])) {
        ++greeting_;
        continue;
      }
      if (greeting_ == kGreeting.size() && byte == '.') continue;  // "Welcome.." dots
      greeting_ = 0;
    }
    if (isSpace(byte)) continue;
    LegacyEvent event = decode(byte);
    if (event.kind == LegacyEvent::Kind::Message && event.message.command == Command::Welcome) {
      greeting_ = 1;
    }
    events.push_back(std::move(event));
  }
  return events;
}

}  // namespace omni::referee_bridge
