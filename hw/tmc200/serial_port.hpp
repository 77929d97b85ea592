#pragma once
// A POSIX serial port as the TMC200 needs it: 57,600 baud 8N1, raw, no flow control,
// non-blocking with poll() timeouts. Works on a real tty (/dev/ttyUSB*) and on the slave side
// of a pseudo-terminal (the emulator), where the baud rate is accepted and ignored.

#include <chrono>
#include <string>
#include <string_view>

#include "tmc200/byte_stream.hpp"

namespace omni::hw::tmc200 {

/// A serial port by path. Constructing does not open it; open() does (and reopens). Every
/// error is a std::system_error whose message starts with "serial <path>:".
class SerialPort final : public ByteStream {
 public:
  /// Throws std::invalid_argument unless the path is non-empty and the baud rate is one of
  /// 9600, 19200, 38400, 57600, 115200, 230400.
  explicit SerialPort(std::string path, int baud = 57600);
  ~SerialPort() override;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  void open() override;
  void close() override;
  bool isOpen() const override { return fd_ >= 0; }
  void write(std::string_view bytes, std::chrono::milliseconds timeout) override;
  bool waitReadable(std::chrono::milliseconds timeout) override;
  std::string readAvailable() override;
  std::size_t flushInput() override;
  const std::string& name() const override { return path_; }

  int baud() const { return baud_; }
  /// The file descriptor while open (−1 closed), for a caller's own poll() loop.
  int fd() const { return fd_; }

 private:
  [[noreturn]] void fail(const std::string& what, int error);
  void requireOpen(const char* what) const;

  std::string path_;
  int baud_;
  int fd_ = -1;
};

}  // namespace omni::hw::tmc200
