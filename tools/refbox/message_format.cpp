#include "message_format.hpp"

#include <nlohmann/json.hpp>

namespace omni::refbox {

std::string formatMessage(const OutgoingCommand& message) {
  nlohmann::ordered_json object = nlohmann::ordered_json::object();
  if (message.robot != 0) {
    object["robotID"] = message.robot;
  }
  object["command"] = message.command;
  object["targetTeam"] = message.target;
  // Invalid UTF-8 in a raw target is replaced rather than thrown on: the box never fails to send.
  std::string text = object.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
  text.push_back('\0');
  return text;
}

}  // namespace omni::refbox
