# HAL tests. One executable per library, each linking only that library, so a test can only use
# what its layer exports.
gyrocompass_add_gtest(gyrocompass_hal_tests
  SOURCES
    can_float_dialect_test.cpp
    can_options_test.cpp
    can_sequence_reassembler_test.cpp
    crc32_mpeg2_test.cpp
    csv_file_source_test.cpp
    device_units_test.cpp
    file_channel_test.cpp
    frame_rate_estimator_test.cpp
    kvh_bit_test.cpp
    kvh_decoder_allocation_test.cpp
    kvh_decoder_differential_test.cpp
    kvh_decoder_test.cpp
    kvh_decoder_timing_test.cpp
    kvh_format_a_test.cpp
    kvh_stream_source_test.cpp
    kvh_stream_timing_test.cpp
    option_values_test.cpp
    playback_speed_test.cpp
    reconnect_backoff_test.cpp
    reconnecting_channel_test.cpp
    read_batch_test.cpp
    recording_writers_test.cpp
    serial_options_test.cpp
    source_uri_test.cpp
  LIBS gyrocompass::hal
  LABELS hal)

# Device I/O through pseudo-terminals and socket pairs (no hardware): a fake KVH 1750 on the
# master side of a pty, CAN frames as SOCK_SEQPACKET records.
add_library(gyrocompass_fake_kvh_device STATIC fake_kvh_device.cpp)
target_link_libraries(gyrocompass_fake_kvh_device PUBLIC gyrocompass::hal)
gyrocompass_warnings(gyrocompass_fake_kvh_device)

gyrocompass_add_gtest(gyrocompass_hal_io_tests
  SOURCES
    can_channel_test.cpp
    can_vcan_test.cpp
    serial_channel_test.cpp
    serial_faults_test.cpp
    serial_setup_test.cpp
    serial_timing_test.cpp
  LIBS gyrocompass_fake_kvh_device gyrocompass::hal
  LABELS hal io)

# Acceptance of the device I/O issue: 60 s of 1 kHz device time through a pty with corrupted
# frames and a disconnect, decoded into the static aligner.
gyrocompass_add_gtest(gyrocompass_hal_io_acceptance_tests
  SOURCES serial_acceptance_test.cpp
  LIBS gyrocompass_fake_kvh_device gyrocompass::hal gyrocompass::hal_sim gyrocompass::estimator
       GeographicLib::GeographicLib
  LABELS hal io)

# Independent truth in the simulator tests comes straight from GeographicLib.
gyrocompass_add_gtest(gyrocompass_hal_sim_tests
  SOURCES
    aiding_yaml_test.cpp
    depth_simulator_test.cpp
    dvl_simulator_test.cpp
    coloured_noise_test.cpp
    increment_generator_test.cpp
    navigation_trajectory_test.cpp
    sim_channel_test.cpp
    sim_coloured_options_test.cpp
    sim_noise_test.cpp
    sim_options_test.cpp
    sim_source_test.cpp
    sim_truth_test.cpp
    trajectory_model_test.cpp
    trajectory_options_test.cpp
    truth_csv_test.cpp
    write_simulation_test.cpp
  LIBS gyrocompass::hal_sim GeographicLib::GeographicLib
  LABELS hal)

gyrocompass_add_gtest(gyrocompass_hal_sources_tests
  SOURCES open_source_test.cpp
  LIBS gyrocompass::sources
  LABELS hal)
