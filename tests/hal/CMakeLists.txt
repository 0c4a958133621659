# HAL tests. One executable per library, each linking only that library, so a test can only use
# what its layer exports.
gyrocompass_add_gtest(gyrocompass_hal_tests
  SOURCES
    crc32_mpeg2_test.cpp
    csv_file_source_test.cpp
    file_channel_test.cpp
    kvh_decoder_allocation_test.cpp
    kvh_decoder_test.cpp
    kvh_format_a_test.cpp
    kvh_stream_source_test.cpp
    option_values_test.cpp
    playback_speed_test.cpp
    recording_writers_test.cpp
    source_uri_test.cpp
  LIBS gyrocompass::hal
  LABELS hal)
