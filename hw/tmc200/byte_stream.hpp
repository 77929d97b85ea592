#pragma once
// The transport the driver talks through: a serial port in deployment and in tests (a real
// pty), anything else a test or a future transport needs.

#include <chrono>
#include <cstddef>
#include <string>
#include <string_view>

namespace omni::hw::tmc200 {

/// A bidirectional byte stream that can be lost and reopened. Errors are std::system_error
/// whose message names the device.
class ByteStream {
 public:
  virtual ~ByteStream() = default;

  /// Opens (or reopens) the stream. Throws std::system_error.
  virtual void open() = 0;
  /// Closes the stream; harmless when closed.
  virtual void close() = 0;
  virtual bool isOpen() const = 0;
  /// Writes every byte or throws std::system_error (closed, hung up, or not writable within
  /// the timeout).
  virtual void write(std::string_view bytes, std::chrono::milliseconds timeout) = 0;
  /// Waits up to `timeout` for input; true when bytes (or a hang-up, which the next read
  /// reports) are waiting. Throws std::system_error when closed.
  virtual bool waitReadable(std::chrono::milliseconds timeout) = 0;
  /// Reads what is waiting without blocking (empty when nothing). Throws std::system_error
  /// when the peer has gone (hang-up, EOF, I/O error).
  virtual std::string readAvailable() = 0;
  /// Discards unread input; returns how many bytes were discarded (0 when closed).
  virtual std::size_t flushInput() = 0;
  /// What the stream is connected to, for messages (the device path).
  virtual const std::string& name() const = 0;
};

}  // namespace omni::hw::tmc200
