#include "gyrocompass/nmea/destination.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <string_view>

namespace gyrocompass::nmea {
namespace {

TEST(NmeaDestination, Udp) {
  const Destination d = parse_destination("udp://127.0.0.1:10110");
  EXPECT_EQ(d.kind, Destination::Kind::kUdp);
  EXPECT_EQ(d.host, "127.0.0.1");
  EXPECT_EQ(d.port, 10110);
  EXPECT_EQ(to_string(d), "udp://127.0.0.1:10110");
  EXPECT_EQ(parse_destination("UDP://127.0.0.1:10110").port, 10110);  // schemes ignore case
}

TEST(NmeaDestination, SerialWithAndWithoutBaud) {
  const Destination d = parse_destination("serial:///dev/ttyUSB0?baud=38400");
  EXPECT_EQ(d.kind, Destination::Kind::kSerial);
  EXPECT_EQ(d.path, "/dev/ttyUSB0");
  EXPECT_EQ(d.baud, 38400U);
  EXPECT_EQ(parse_destination("serial:///dev/ttyS1").baud, 4800U);
}

TEST(NmeaDestination, RejectsWithAMessageNamingTheUri) {
  for (const char* bad :
       {"", "tcp://h:1", "udp://host", "udp://:5", "udp://h:0", "udp://h:70000", "udp://h:12x",
        "serial://dev/tty", "serial:///dev/tty?baud=1234", "serial:///dev/tty?parity=odd"}) {
    try {
      (void)parse_destination(bad);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + bad + "'"), std::string::npos)
          << e.what();
    }
  }
}

TEST(NmeaDestination, MessagesSayWhatIsWrong) {
  const auto error_of = [](std::string_view uri) -> std::string {
    try {
      (void)parse_destination(uri);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no error)";
  };
  const std::string allowed = " (allowed: udp://HOST:PORT or serial:///dev/ttyX?baud=4800)";
  EXPECT_EQ(error_of("tcp://h:1"), "NMEA destination 'tcp://h:1': unknown scheme" + allowed);
  EXPECT_EQ(error_of("/dev/ttyS0"), "NMEA destination '/dev/ttyS0': missing '://'" + allowed);
  EXPECT_EQ(error_of("udp://h:1?ttl=2"),
            "NMEA destination 'udp://h:1?ttl=2': udp:// takes no options" + allowed);
  EXPECT_EQ(
      error_of("serial:///dev/tty?parity=odd"),
      "NMEA destination 'serial:///dev/tty?parity=odd': unknown option 'parity=odd'" + allowed);
  EXPECT_EQ(error_of("serial:///dev/tty?baud"),
            "NMEA destination 'serial:///dev/tty?baud': option 'baud' has no '=' (write "
            "key=value)" +
                allowed);
  EXPECT_EQ(error_of("serial:///dev/tty?baud=4800&"),
            "NMEA destination 'serial:///dev/tty?baud=4800&': empty option (stray '&')" + allowed);
}

}  // namespace
}  // namespace gyrocompass::nmea
