#include "frame/logging.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <stdexcept>

#include "frame/config_text.hpp"

namespace omni::frame {

namespace {

spdlog::level::level_enum toSpdlog(LogLevel level) {
  switch (level) {
    case LogLevel::Trace:
      return spdlog::level::trace;
    case LogLevel::Debug:
      return spdlog::level::debug;
    case LogLevel::Info:
      return spdlog::level::info;
    case LogLevel::Warn:
      return spdlog::level::warn;
    case LogLevel::Error:
      return spdlog::level::err;
    case LogLevel::Off:
      return spdlog::level::off;
  }
  return spdlog::level::warn;
}

// The tag goes into an spdlog pattern, where '%' starts a flag.
std::string escapePattern(const std::string& text) {
  std::string out;
  for (const char c : text) {
    out += c;
    if (c == '%') out += '%';
  }
  return out;
}

}  // namespace

std::string_view toString(LogLevel level) {
  switch (level) {
    case LogLevel::Trace:
      return "trace";
    case LogLevel::Debug:
      return "debug";
    case LogLevel::Info:
      return "info";
    case LogLevel::Warn:
      return "warn";
    case LogLevel::Error:
      return "error";
    case LogLevel::Off:
      return "off";
  }
  return "warn";
}

std::optional<LogLevel> parseLogLevel(std::string_view text) {
  for (const LogLevel level : {LogLevel::Trace, LogLevel::Debug, LogLevel::Info, LogLevel::Warn,
                               LogLevel::Error, LogLevel::Off}) {
    if (text == toString(level)) return level;
  }
  return std::nullopt;
}

std::string logTag(const LogIdentity& who) {
  std::string tag = "[" + who.process;
  if (who.team_slot) {
    tag += " team " + std::to_string(*who.team_slot);
    if (!who.team_name.empty()) tag += " (" + who.team_name + ")";
  }
  if (who.robot) tag += " robot " + std::to_string(*who.robot);
  return tag + "]";
}

void configureLogger(spdlog::logger& logger, const LogIdentity& who, LogLevel level) {
  logger.set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%^%l%$] " + escapePattern(logTag(who)) + " %v");
  logger.set_level(toSpdlog(level));
  logger.flush_on(spdlog::level::warn);
}

std::shared_ptr<spdlog::logger> setupLogging(const LogIdentity& who, LogLevel level) {
  auto sink = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  auto logger = std::make_shared<spdlog::logger>(who.process, std::move(sink));
  configureLogger(*logger, who, level);
  spdlog::set_default_logger(logger);
  return logger;
}

RateLimitedLog::RateLimitedLog(std::shared_ptr<spdlog::logger> logger, std::string pattern,
                               std::chrono::nanoseconds window, LogLevel level)
    : logger_(std::move(logger)), window_ns_(window.count()), level_(level) {
  if (!logger_) throw std::invalid_argument("RateLimitedLog: logger must not be null");
  if (window.count() <= 0) {
    throw std::invalid_argument("RateLimitedLog: window must be > 0 ns, got " +
                                std::to_string(window.count()));
  }
  const auto at = pattern.find("{}");
  if (at == std::string::npos || pattern.find("{}", at + 2) != std::string::npos) {
    throw std::invalid_argument("RateLimitedLog: pattern '" + pattern +
                                "' must contain exactly one {} for the count");
  }
  before_ = pattern.substr(0, at);
  after_ = pattern.substr(at + 2);
}

namespace {

// Seconds, rounded to the millisecond: "5", "0.25", "12.5".
std::string seconds(std::int64_t ns) {
  return detail::formatNumber(std::round(static_cast<double>(ns) / 1e6) / 1e3);
}

}  // namespace

bool RateLimitedLog::emitLocked(std::int64_t now_ns) {
  std::string line = before_ + std::to_string(pending_) + after_;
  if (!last_emit_ns_) {
    if (!last_detail_.empty()) line += ": " + last_detail_;
    line += " (repeats are summarised every " + seconds(window_ns_) + " s)";
  } else {
    line += " in the last " + seconds(now_ns - *last_emit_ns_) + " s";
    if (!last_detail_.empty()) line += " (last: " + last_detail_ + ")";
  }
  logger_->log(toSpdlog(level_), "{}", line);
  last_emit_ns_ = now_ns;
  pending_ = 0;
  return true;
}

bool RateLimitedLog::record(std::int64_t now_ns, std::string_view detail) {
  const std::lock_guard lock(mutex_);
  ++pending_;
  ++total_;
  last_detail_ = detail::oneLine(detail, 200);
  if (!last_emit_ns_ || now_ns - *last_emit_ns_ >= window_ns_) return emitLocked(now_ns);
  return false;
}

bool RateLimitedLog::flush(std::int64_t now_ns) {
  const std::lock_guard lock(mutex_);
  if (pending_ == 0 || !last_emit_ns_ || now_ns - *last_emit_ns_ < window_ns_) return false;
  return emitLocked(now_ns);
}

std::uint64_t RateLimitedLog::pending() const {
  const std::lock_guard lock(mutex_);
  return pending_;
}

std::uint64_t RateLimitedLog::total() const {
  const std::lock_guard lock(mutex_);
  return total_;
}

}  // namespace omni::frame
