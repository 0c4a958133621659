#pragma once
// A fake KVH 1750 on the master side of a pseudo-terminal, for serial tests without hardware.
// The slave is reached through a symlink (`link`) that the URI names: unplug() closes the pty
// and removes the link (like a USB adapter's device node vanishing), replug() makes a new pty
// and points the link at its slave.

#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "gyrocompass/hal/kvh_bit.hpp"
#include "gyrocompass/hal/kvh_format_a.hpp"

namespace gyrocompass::hal::test {

class FakeKvhDevice {
 public:
  struct Options {
    /// Device clock [Hz]: frame k is due k / rate_hz after the start. 0 = as fast as the pty
    /// takes the bytes (device time is then only in the frames).
    double rate_hz = 1000.0;
    /// Frame contents by frame number (the device sets the sequence byte). Default: make_frame.
    std::function<KvhFrame(std::uint64_t)> frame_source;
    /// Corrupt (one payload byte flipped, CRC wrong) every Nth frame (frames N-1, 2N-1, ...);
    /// 0 = never.
    std::uint64_t corrupt_every = 0;
    /// Stop after this many frames in total (0 = unlimited); raise it with allow_frames().
    std::uint64_t frame_limit = 0;
    /// Send nothing until allow_frames() is called.
    bool hold = false;
    std::array<std::uint8_t, kBitStatusBytes> bit_status{0x7F, 0x7F, 0x7F, 0x7F, 0x7F, 0x7F};
    std::set<std::string> reject;  ///< commands answered "INVALID,<echo>" (upper case, no CR LF)
    std::set<std::string> ignore;  ///< commands never answered
  };

  FakeKvhDevice(std::filesystem::path link, Options options);
  ~FakeKvhDevice();
  FakeKvhDevice(const FakeKvhDevice&) = delete;
  FakeKvhDevice& operator=(const FakeKvhDevice&) = delete;

  /// Closes the pty (the reader sees a hang-up) and removes the link.
  void unplug();
  /// The line goes dead after `frames` frames in all: later frames are still produced on the
  /// device clock (the sequence counter runs on) but lost, until resume(). Lets a test read every
  /// byte sent before it pulls the plug, and hold the stream after replug() until the reader has
  /// opened the new port (an open flushes what arrived before it, as on a real serial port).
  void go_silent_after(std::uint64_t frames);
  /// Ends go_silent_after(): the next frame due on the clock is sent.
  void resume();
  /// A new pty; the link points at its slave.
  void replug();
  /// Lets the stream run up to `total` frames in all (ends a hold).
  void allow_frames(std::uint64_t total);
  /// The next frame's sequence counter jumps by `frames` (frames lost on the line).
  void skip_frames(std::uint64_t frames);

  /// Frames written completely to the pty so far, and how many of them were corrupted.
  [[nodiscard]] std::uint64_t frames_sent() const { return frames_sent_.load(); }
  [[nodiscard]] std::uint64_t corrupted_sent() const { return corrupted_sent_.load(); }
  /// "Invalid" frames sent after a configuration change (status 0, must never be decoded).
  [[nodiscard]] std::uint64_t invalid_sent() const { return invalid_sent_.load(); }
  /// Frames the paced device produced while unplugged or silent (lost).
  [[nodiscard]] std::uint64_t frames_lost() const { return frames_lost_.load(); }
  /// Every command line received, in order (upper case, without CR LF).
  [[nodiscard]] std::vector<std::string> commands() const;
  /// Waits until frames_sent() >= count; false on timeout.
  bool wait_for_frames(std::uint64_t count, std::chrono::milliseconds timeout) const;
  [[nodiscard]] const std::filesystem::path& link() const { return link_; }
  /// The current setting of a command (e.g. "DR" -> "1000"), empty if never set.
  [[nodiscard]] std::string setting(const std::string& name) const;

 private:
  void open_pty();   // under mutex_
  void close_pty();  // under mutex_
  void run();
  void handle_line(const std::string& line);  // under mutex_
  void queue_frame();                         // under mutex_
  void reply(const std::string& text);        // under mutex_

  std::filesystem::path link_;
  Options options_;
  mutable std::mutex mutex_;
  mutable std::condition_variable sent_changed_;
  int master_ = -1;
  int slave_ = -1;
  bool config_mode_ = false;
  bool changed_ = false;
  int invalid_pending_ = 0;
  enum class Kind { kFrame, kCorrupt, kInvalid, kReply };
  struct Item {
    std::vector<std::uint8_t> bytes;
    Kind kind = Kind::kReply;
    std::size_t written = 0;
  };
  void write_pending();      // under mutex_
  std::vector<Item> queue_;  // bytes waiting for the pty, front first
  std::string input_;
  std::vector<std::string> commands_;
  std::vector<std::pair<std::string, std::string>> settings_;
  std::uint64_t next_frame_ = 0;  // frames generated (including lost ones)
  std::uint8_t sequence_ = 0;
  std::uint64_t limit_ = 0;
  std::uint64_t silent_from_ = UINT64_MAX;  // frames from this number on are lost
  bool held_ = false;
  std::chrono::steady_clock::time_point start_;
  std::atomic<std::uint64_t> frames_sent_{0};
  std::atomic<std::uint64_t> corrupted_sent_{0};
  std::atomic<std::uint64_t> invalid_sent_{0};
  std::atomic<std::uint64_t> frames_lost_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace gyrocompass::hal::test
