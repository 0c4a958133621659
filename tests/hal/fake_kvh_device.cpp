#include "fake_kvh_device.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <stdexcept>

#include "frame_builder.hpp"

namespace gyrocompass::hal::test {
namespace {

constexpr std::size_t kMaxQueuedItems = 4096;
constexpr std::size_t kFastQueueItems = 64;
constexpr std::size_t kCorruptByte = 10;
constexpr std::chrono::milliseconds kPollSlice{1};

std::string upper(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](char c) {
    return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c;
  });
  return text;
}

bool one_of(const std::string& value, std::initializer_list<const char*> allowed) {
  return std::any_of(allowed.begin(), allowed.end(),
                     [&value](const char* a) { return value == a; });
}

}  // namespace

FakeKvhDevice::FakeKvhDevice(std::filesystem::path link, Options options)
    : link_(std::move(link)),
      options_(std::move(options)),
      limit_(options_.frame_limit),
      held_(options_.hold) {
  if (!options_.frame_source) {
    options_.frame_source = [](std::uint64_t n) {
      return make_frame(static_cast<std::uint8_t>(n % 128));
    };
  }
  {
    const std::lock_guard lock(mutex_);
    open_pty();
    start_ = std::chrono::steady_clock::now();
  }
  thread_ = std::thread([this] { run(); });
}

FakeKvhDevice::~FakeKvhDevice() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  const std::lock_guard lock(mutex_);
  close_pty();
}

void FakeKvhDevice::open_pty() {
  char name[256] = {};
  if (::openpty(&master_, &slave_, name, nullptr, nullptr) != 0) {
    throw std::runtime_error("openpty failed");
  }
  termios tio{};
  ::tcgetattr(slave_, &tio);
  ::cfmakeraw(&tio);
  ::tcsetattr(slave_, TCSANOW, &tio);
  ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
  const auto temp = link_.string() + ".new";
  std::filesystem::remove(temp);
  std::filesystem::create_symlink(name, temp);
  std::filesystem::rename(temp, link_);
}

void FakeKvhDevice::close_pty() {
  if (master_ >= 0) ::close(master_);
  if (slave_ >= 0) ::close(slave_);
  master_ = -1;
  slave_ = -1;
  std::error_code ignored;
  std::filesystem::remove(link_, ignored);
  queue_.clear();
  input_.clear();
}

void FakeKvhDevice::unplug() {
  const std::lock_guard lock(mutex_);
  close_pty();
}

void FakeKvhDevice::go_silent_after(std::uint64_t frames) {
  const std::lock_guard lock(mutex_);
  silent_from_ = frames;
}

void FakeKvhDevice::resume() {
  const std::lock_guard lock(mutex_);
  silent_from_ = UINT64_MAX;
}

void FakeKvhDevice::replug() {
  const std::lock_guard lock(mutex_);
  if (master_ < 0) open_pty();
}

void FakeKvhDevice::allow_frames(std::uint64_t total) {
  const std::lock_guard lock(mutex_);
  limit_ = total;
  if (held_ && options_.rate_hz > 0.0) {  // the clock starts now
    start_ =
        std::chrono::steady_clock::now() -
        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
            std::chrono::duration<double>(static_cast<double>(next_frame_) / options_.rate_hz));
  }
  held_ = false;
}

void FakeKvhDevice::skip_frames(std::uint64_t frames) {
  const std::lock_guard lock(mutex_);
  sequence_ = static_cast<std::uint8_t>((sequence_ + frames) % 128);
}

std::vector<std::string> FakeKvhDevice::commands() const {
  const std::lock_guard lock(mutex_);
  return commands_;
}

std::string FakeKvhDevice::setting(const std::string& name) const {
  const std::lock_guard lock(mutex_);
  for (auto it = settings_.rbegin(); it != settings_.rend(); ++it) {
    if (it->first == name) return it->second;
  }
  return {};
}

bool FakeKvhDevice::wait_for_frames(std::uint64_t count, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  return sent_changed_.wait_for(lock, timeout, [&] { return frames_sent_.load() >= count; });
}

void FakeKvhDevice::reply(const std::string& text) {
  Item item;
  item.bytes.assign(text.begin(), text.end());
  item.bytes.push_back('\r');
  item.bytes.push_back('\n');
  queue_.push_back(std::move(item));
}

void FakeKvhDevice::handle_line(const std::string& raw) {
  const std::string line = upper(raw);
  commands_.push_back(line);
  if (options_.ignore.count(line) != 0) return;
  const std::string echo = line.size() > 1 ? line.substr(1) : line;
  if (options_.reject.count(line) != 0) {
    reply("INVALID," + echo);
    return;
  }
  if (line == "=CONFIG,1") {
    config_mode_ = true;
    reply(echo);
    return;
  }
  if (line == "=CONFIG,0") {
    config_mode_ = false;
    if (changed_) invalid_pending_ = 2;
    changed_ = false;
    // The stream resumes from now on, without a burst of the frames "missed" in config mode.
    if (options_.rate_hz > 0.0) {
      start_ =
          std::chrono::steady_clock::now() -
          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
              std::chrono::duration<double>(static_cast<double>(next_frame_) / options_.rate_hz));
    }
    return;
  }
  if (!config_mode_) return;  // the real device ignores most commands outside config mode
  if (line == "?BIT") {
    Item item;
    const auto bit = encode_kvh_bit(options_.bit_status);
    item.bytes.assign(bit.begin(), bit.end());
    queue_.push_back(std::move(item));
    return;
  }
  const auto comma = line.find(',');
  const std::string name = comma == std::string::npos ? line.substr(1) : line.substr(1, comma - 1);
  const std::string value = comma == std::string::npos ? "" : line.substr(comma + 1);
  bool ok = false;
  if (line[0] == '=' && name == "DR") {
    ok = one_of(value, {"1", "5", "10", "25", "50", "100", "250", "500", "750", "1000"});
  } else if (line[0] == '=' && name == "ROTFMT") {
    ok = one_of(value, {"DELTA", "RATE"});
  } else if (line[0] == '=' && name == "ROTUNITS") {
    ok = one_of(value, {"DEG", "RAD"});
  } else if (line[0] == '=' && name == "TEMPUNITS") {
    ok = one_of(value, {"C", "F", "C_100", "F_100"});
  }
  if (!ok) {
    reply("INVALID," + echo);
    return;
  }
  settings_.emplace_back(name, value);
  if (name != "ROTUNITS") changed_ = true;  // DR, ROTFMT, TEMPUNITS invalidate 2 messages
  reply(echo);
}

void FakeKvhDevice::queue_frame() {
  const std::uint64_t n = next_frame_++;
  KvhFrame frame = options_.frame_source(n);
  frame.sequence = sequence_;
  sequence_ = static_cast<std::uint8_t>((sequence_ + 1) % 128);
  Item item;
  item.kind = Kind::kFrame;
  if (invalid_pending_ > 0) {
    --invalid_pending_;
    frame.status = 0x00;
    frame.gyro = {1000.0f, 1000.0f, 1000.0f};
    item.kind = Kind::kInvalid;
  }
  const auto bytes = encode_format_a(frame);
  item.bytes.assign(bytes.begin(), bytes.end());
  if (item.kind == Kind::kFrame && options_.corrupt_every != 0 &&
      (n + 1) % options_.corrupt_every == 0) {
    item.bytes[kCorruptByte] ^= 0x5A;
    item.kind = Kind::kCorrupt;
  }
  if (master_ < 0 || n >= silent_from_ || queue_.size() >= kMaxQueuedItems) {
    ++frames_lost_;
    return;
  }
  queue_.push_back(std::move(item));
}

void FakeKvhDevice::write_pending() {
  // Everything due goes out in one write, as a USB serial adapter hands the host one transfer:
  // a device thread that fell behind must not trickle a burst out frame by frame, or the reader
  // would see the first frames of the burst arrive late, which no real device clock does.
  if (master_ < 0 || queue_.empty()) return;
  std::vector<std::uint8_t> bytes;
  for (const Item& item : queue_) {
    bytes.insert(bytes.end(), item.bytes.begin() + static_cast<std::ptrdiff_t>(item.written),
                 item.bytes.end());
  }
  const ssize_t put = ::write(master_, bytes.data(), bytes.size());
  if (put <= 0) return;  // EAGAIN: the pty is full
  auto left = static_cast<std::size_t>(put);
  std::size_t done = 0;
  while (done < queue_.size() && left > 0) {
    Item& item = queue_[done];
    const std::size_t take = std::min(left, item.bytes.size() - item.written);
    item.written += take;
    left -= take;
    if (item.written < item.bytes.size()) break;
    if (item.kind == Kind::kCorrupt) {
      ++corrupted_sent_;
      ++frames_sent_;
    } else if (item.kind == Kind::kInvalid) {
      ++invalid_sent_;
    } else if (item.kind == Kind::kFrame) {
      ++frames_sent_;
    }
    ++done;
  }
  queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(done));
  sent_changed_.notify_all();
}

void FakeKvhDevice::run() {
  std::array<char, 256> chunk{};
  while (!stop_) {
    std::unique_lock lock(mutex_);
    const bool may_stream = !held_ && !config_mode_ && (limit_ == 0 || next_frame_ < limit_);
    if (may_stream && options_.rate_hz > 0.0) {
      const double elapsed_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
      auto due = static_cast<std::uint64_t>(elapsed_s * options_.rate_hz) + 1;
      if (limit_ != 0) due = std::min(due, limit_);
      while (next_frame_ < due) queue_frame();
    } else if (may_stream && master_ >= 0) {
      while (queue_.size() < kFastQueueItems && (limit_ == 0 || next_frame_ < limit_)) {
        queue_frame();
      }
    }
    write_pending();
    if (master_ < 0) {
      lock.unlock();
      std::this_thread::sleep_for(kPollSlice);
      continue;
    }
    pollfd request{master_, static_cast<short>(POLLIN | (queue_.empty() ? 0 : POLLOUT)), 0};
    (void)::poll(&request, 1, static_cast<int>(kPollSlice.count()));
    if ((request.revents & POLLIN) != 0) {
      const ssize_t got = ::read(master_, chunk.data(), chunk.size());
      for (ssize_t i = 0; i < got; ++i) {
        const char c = chunk[static_cast<std::size_t>(i)];
        if (c == '\r' || c == '\n') {
          if (!input_.empty()) handle_line(input_);
          input_.clear();
        } else {
          input_ += c;
        }
      }
    }
    write_pending();
  }
}

}  // namespace gyrocompass::hal::test
