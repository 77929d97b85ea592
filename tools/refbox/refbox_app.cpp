#include "refbox_app.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <array>
#include <cerrno>

#include "frame/logging.hpp"

namespace omni::refbox {
namespace {

constexpr Millis kIdleWake(200);
constexpr auto kFlushTime = std::chrono::milliseconds(1500);

std::int64_t toNs(Millis t) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(t).count();
}

}  // namespace

RefBoxApp::RefBoxApp(RefBox& box, TcpServer& server, AppOptions options, std::ostream& out,
                     std::shared_ptr<spdlog::logger> log, CallInbox* inbox)
    : box_(box),
      server_(server),
      options_(std::move(options)),
      out_(out),
      log_(std::move(log)),
      invalid_log_(std::make_unique<frame::RateLimitedLog>(
          log_, "dropped {} invalid worldstate messages", std::chrono::seconds(5))),
      rejected_log_(std::make_unique<frame::RateLimitedLog>(log_, "rejected {} connections",
                                                            std::chrono::seconds(5))),
      inbox_(inbox),
      start_(std::chrono::steady_clock::now()) {}

RefBoxApp::~RefBoxApp() = default;

Millis RefBoxApp::now() const {
  return std::chrono::duration_cast<Millis>(std::chrono::steady_clock::now() - start_);
}

void RefBoxApp::apply(Actions&& actions) {
  for (const Write& w : actions.writes) {
    server_.send(w.to, w.bytes);
  }
  for (const ConnectionId id : actions.close) {
    server_.closeAfterFlush(id);
  }
  for (const Note& note : actions.notes) {
    switch (note.level) {
      case Note::Level::BadInput:
        invalid_log_->record(toNs(now()), note.text);
        break;
      case Note::Level::Rejected:
        rejected_log_->record(toNs(now()), note.text);
        break;
      case Note::Level::Warn:
        log_->warn("{}", note.text);
        break;
      case Note::Level::Info:
        log_->info("{}", note.text);
        break;
    }
  }
}

void RefBoxApp::onAccept(TcpServer::ConnectionId id, const std::string& address) {
  apply(box_.onConnect(id, address, now()));
}

void RefBoxApp::onData(TcpServer::ConnectionId id, std::string_view bytes) {
  apply(box_.onData(id, bytes));
}

void RefBoxApp::onClosed(TcpServer::ConnectionId id) { apply(box_.onClosed(id)); }

bool RefBoxApp::perform(const ParsedLine& line, const char* source) {
  if (line.kind == ParsedLine::Kind::Raw) {
    apply(box_.sendRaw(line.raw));
    return true;
  }
  RefBox::SendResult result = box_.send(line.request);
  if (!result.error.empty()) {
    log_->warn("{}: {}", source, result.error);
    return false;
  }
  apply(std::move(result.actions));
  return true;
}

void RefBoxApp::runScript(Millis t) {
  if (!script_start_) {
    return;
  }
  while (next_entry_ < options_.script.size()) {
    const ScriptEntry& entry = options_.script[next_entry_];
    const Millis due = *script_start_ + Millis(static_cast<std::int64_t>(entry.time_s * 1000.0));
    if (due > t) {
      return;
    }
    const std::string where = "script line " + std::to_string(entry.line);
    if (perform(entry.action, where.c_str())) {
      ++script_sent_;
    } else {
      ++script_refused_;
    }
    ++next_entry_;
  }
  if (options_.exit_after_script) {
    quit_ = true;
  }
}

void RefBoxApp::takeCalls() {
  if (inbox_ == nullptr) {
    return;
  }
  for (const msg::ArbiterCall& call : inbox_->takeAll()) {
    ArbiterCallMapper::Result mapped = mapper_.map(call);
    switch (mapped.outcome) {
      case ArbiterCallMapper::Outcome::Send:
        waiting_calls_.push_back(std::move(mapped.request));
        break;
      case ArbiterCallMapper::Outcome::Duplicate:
        ++calls_duplicate_;
        log_->debug("{}", mapped.reason);
        break;
      case ArbiterCallMapper::Outcome::Invalid:
        ++calls_invalid_;
        log_->warn("{}", mapped.reason);
        break;
    }
  }
}

void RefBoxApp::sendWaitingCalls() {
  if (!script_start_) {
    return;
  }
  while (!waiting_calls_.empty()) {
    ParsedLine line;
    line.kind = ParsedLine::Kind::Command;
    line.request = std::move(waiting_calls_.front());
    waiting_calls_.pop_front();
    if (perform(line, "arbiter call")) {
      ++calls_sent_;
    } else {
      ++calls_refused_;
    }
  }
}

void RefBoxApp::readCommands() {
  std::array<char, 4096> buffer;
  const ssize_t n = ::read(options_.command_fd, buffer.data(), buffer.size());
  if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
    return;
  }
  if (n <= 0) {
    quit_ = true;  // the end of the person's input ends the run, as a shell's would
    return;
  }
  command_buffer_.append(buffer.data(), static_cast<std::size_t>(n));
  std::size_t newline;
  while ((newline = command_buffer_.find('\n')) != std::string::npos && !quit_) {
    const std::string text = command_buffer_.substr(0, newline);
    command_buffer_.erase(0, newline + 1);
    ++terminal_commands_;
    try {
      const ParsedLine line = parseCommandLine(text);
      switch (line.kind) {
        case ParsedLine::Kind::Empty:
          break;
        case ParsedLine::Kind::Help:
          out_ << commandHelp();
          break;
        case ParsedLine::Kind::Status:
          out_ << box_.statusText();
          break;
        case ParsedLine::Kind::Quit:
          quit_ = true;
          break;
        case ParsedLine::Kind::Command:
        case ParsedLine::Kind::Raw: {
          if (line.kind == ParsedLine::Kind::Raw) {
            apply(box_.sendRaw(line.raw));
            out_ << "sent raw\n";
            break;
          }
          RefBox::SendResult result = box_.send(line.request);
          if (!result.error.empty()) {
            out_ << "error: " << result.error << "\n";
            break;
          }
          const bool held = result.held;
          apply(std::move(result.actions));
          out_ << (held ? "held back until the next game-state change\n" : "sent\n");
          break;
        }
      }
    } catch (const ParseError& e) {
      out_ << "error: " << e.what() << "\n";
    }
    out_.flush();
  }
}

void RefBoxApp::run(int stop_fd) {
  while (!quit_) {
    const Millis t = now();
    apply(box_.poll(t));
    if (!script_start_ && box_.welcomedTeams() >= options_.wait_teams) {
      script_start_ = t;
    }
    runScript(t);
    sendWaitingCalls();
    invalid_log_->flush(toNs(t));
    rejected_log_->flush(toNs(t));
    if (quit_) {
      break;
    }
    Millis timeout = kIdleWake;
    if (const std::optional<Millis> next = box_.nextDeadline()) {
      timeout = std::min(timeout, std::max(Millis(0), *next - t));
    }
    if (script_start_ && next_entry_ < options_.script.size()) {
      const Millis due =
          *script_start_ +
          Millis(static_cast<std::int64_t>(options_.script[next_entry_].time_s * 1000.0));
      timeout = std::min(timeout, std::max(Millis(0), due - t));
    }
    std::vector<int> extra{stop_fd};
    if (options_.command_fd >= 0) {
      extra.push_back(options_.command_fd);
    }
    if (inbox_ != nullptr) {
      extra.push_back(inbox_->fd());
    }
    const std::vector<int> ready = server_.pollOnce(*this, timeout, extra);
    for (const int fd : ready) {
      if (fd == stop_fd) {
        quit_ = true;
      } else if (fd == options_.command_fd) {
        readCommands();
      } else if (inbox_ != nullptr && fd == inbox_->fd()) {
        takeCalls();
      }
    }
  }
  const auto until = std::chrono::steady_clock::now() + kFlushTime;
  while (!server_.idle() && std::chrono::steady_clock::now() < until) {
    server_.pollOnce(*this, Millis(20));
  }
}

nlohmann::json RefBoxApp::stats() const {
  nlohmann::json out = box_.stats();
  out["script"] = {{"sent", script_sent_},
                   {"refused", script_refused_},
                   {"left", options_.script.size() - next_entry_}};
  out["terminal_lines"] = terminal_commands_;
  out["arbiter_calls"] = {{"sent", calls_sent_},
                          {"refused", calls_refused_},
                          {"duplicate", calls_duplicate_},
                          {"invalid", calls_invalid_},
                          {"waiting", waiting_calls_.size()}};
  return out;
}

}  // namespace omni::refbox
