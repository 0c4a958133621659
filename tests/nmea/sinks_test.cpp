#include "gyrocompass/nmea/sinks.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <stdexcept>
#include <string>

#include "gyrocompass/nmea/sentences.hpp"
#include "nmea_parser.hpp"
#include "udp_receiver.hpp"

namespace gyrocompass::nmea {
namespace {

TEST(NmeaUdpSink, OneDatagramPerSentence) {
  test::UdpReceiver rx;
  UdpSink sink("127.0.0.1", rx.port());
  ASSERT_TRUE(sink.write(hdt(42.0)));
  ASSERT_TRUE(sink.write(hdt(std::nullopt)));
  EXPECT_EQ(rx.receive(2000), hdt(42.0));
  EXPECT_EQ(rx.receive(2000), hdt(std::nullopt));
  EXPECT_EQ(sink.written(), 2U);
  EXPECT_EQ(sink.dropped(), 0U);
}

TEST(NmeaUdpSink, UnresolvableHostThrows) {
  EXPECT_THROW(UdpSink("no-such-host.invalid", 10110), std::runtime_error);
}

struct Pty {
  int master = -1;
  int slave = -1;
  std::string name;
  Pty() {
    std::array<char, 256> buf{};
    if (::openpty(&master, &slave, buf.data(), nullptr, nullptr) != 0)
      throw std::runtime_error("openpty");
    name = buf.data();
  }
  ~Pty() {
    ::close(master);
    ::close(slave);
  }
  Pty(const Pty&) = delete;
  Pty& operator=(const Pty&) = delete;
  std::string read_all() const {
    std::string out;
    std::array<char, 4096> buf{};
    const int flags = ::fcntl(master, F_GETFL);
    ::fcntl(master, F_SETFL, flags | O_NONBLOCK);
    while (true) {
      const ssize_t n = ::read(master, buf.data(), buf.size());
      if (n <= 0) break;
      out.append(buf.data(), static_cast<std::size_t>(n));
    }
    return out;
  }
};

TEST(NmeaSerialSink, WritesSentencesToAPty) {
  const Pty pty;
  SerialSink sink(pty.name, 4800);
  ASSERT_TRUE(sink.write(hdt(1.5)));
  ASSERT_TRUE(sink.write(phtro(PitchRoll{.pitch_deg = 1.0, .roll_deg = -2.0})));
  EXPECT_EQ(pty.read_all(), hdt(1.5) + phtro(PitchRoll{.pitch_deg = 1.0, .roll_deg = -2.0}));
}

TEST(NmeaSerialSink, NeverBlocksAndDropsWholeSentencesWhenNobodyReads) {
  const Pty pty;
  SerialSink sink(pty.name, 115200);
  const std::string s = hdt(123.45);
  // ~380 kB: far more than the pty buffer. A blocking write would hang here (ctest timeout).
  for (int i = 0; i < 20000; ++i) sink.write(s);
  EXPECT_GT(sink.dropped(), 0U);
  EXPECT_EQ(sink.written() + sink.dropped(), 20000U);
  // What reached the line is whole sentences (a partly taken one is finished first).
  std::string line = pty.read_all();
  sink.write(s);  // flushes a pending rest, if any
  line += pty.read_all();
  std::size_t pos = 0;
  std::size_t whole = 0;
  while (pos < line.size()) {
    const std::size_t end = line.find("\r\n", pos);
    if (end == std::string::npos) break;
    ASSERT_TRUE(test::parse(line.substr(pos, end + 2 - pos))) << line.substr(pos, end + 2 - pos);
    ++whole;
    pos = end + 2;
  }
  EXPECT_GT(whole, 0U);
}

TEST(NmeaSerialSink, MissingDeviceThrows) {
  EXPECT_THROW(SerialSink("/dev/does-not-exist", 4800), std::runtime_error);
  EXPECT_THROW(SerialSink("/dev/null", 4800), std::runtime_error);  // not a terminal
}

TEST(NmeaSerialSink, At4800BaudOnAPtyASentenceGoesThroughTheHalPort) {
  // GIVEN the sink on a pty at 4800 baud, a rate the HAL port takes although the KVH 1750 lacks it
  const Pty pty;
  SerialSink sink(pty.name, 4800);
  // THEN the line is the HAL port's: raw 8N1 at 4800 baud, no flow control
  termios tio{};
  ASSERT_EQ(::tcgetattr(pty.slave, &tio), 0);
  EXPECT_EQ(::cfgetospeed(&tio), static_cast<speed_t>(B4800));
  EXPECT_EQ(tio.c_cflag & CSIZE, static_cast<tcflag_t>(CS8));
  EXPECT_EQ(tio.c_cflag & (CSTOPB | PARENB | CRTSCTS), 0U);
  EXPECT_NE(tio.c_cflag & CLOCAL, 0U);
  // AND a sentence arrives whole
  ASSERT_TRUE(sink.write(hdt(271.25)));
  EXPECT_EQ(pty.read_all(), hdt(271.25));
  EXPECT_EQ(sink.written(), 1U);
  EXPECT_EQ(sink.last_error(), "");
}

TEST(NmeaSerialSink, OpenErrorsNameThePort) {
  try {
    SerialSink sink("/dev/does-not-exist", 4800);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(),
                 "NMEA serial: cannot open serial port '/dev/does-not-exist': No such file or "
                 "directory");
  }
  try {
    SerialSink sink("/dev/null", 4800);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(),
                 "NMEA serial: cannot open serial port '/dev/null': not a terminal device");
  }
}

TEST(NmeaSerialSink, AHungUpLineCountsDropsAndNamesThePort) {
  // GIVEN a sink on a pty whose master side then goes away (as an unplugged adapter)
  int master = -1;
  int slave = -1;
  std::array<char, 256> name{};
  ASSERT_EQ(::openpty(&master, &slave, name.data(), nullptr, nullptr), 0);
  SerialSink sink(name.data(), 9600);
  ::close(master);
  // WHEN a sentence is written THEN it is dropped and the error names the port
  EXPECT_FALSE(sink.write(hdt(10.0)));
  EXPECT_EQ(sink.dropped(), 1U);
  EXPECT_EQ(sink.written(), 0U);
  EXPECT_EQ(sink.last_error(),
            "serial port '" + std::string(name.data()) + "': write: Input/output error");
  ::close(slave);
}

}  // namespace
}  // namespace gyrocompass::nmea
