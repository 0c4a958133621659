# The 2 min soak of issue 15 item 3 (scripts/soak.sh; the 1 h figures are in
# docs/performance.md): `gyrocompass run` at 1 kHz in real time with readers of every topic and
# a tether-profile reader, DDS domain 223. Judged with margins for a loaded 2-core machine: RSS
# after a 40 s warm-up may grow by at most 256 KiB (Cyclone's receive buffers are still being
# first touched then; the 1 h run judges 64 KiB), a few offered deadlines may be missed.
# Under AddressSanitizer freed memory is held in its quarantine (up to 256 MiB) and RSS grows by
# design: there the RSS is reported but judged against 1 GiB only; the streams, deadlines and
# heading are judged as everywhere. The RSS criterion proper is the plain build's (scripts/test.sh
# with GYROCOMPASS_SANITIZE=0, and the 1 h soak).
set(soak_rss_limit_kib 256)
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
  set(soak_rss_limit_kib 1048576)
endif()
add_test(NAME gyrocompass_soak_2min
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/soak.sh 120 ${PROJECT_BINARY_DIR})
set_tests_properties(gyrocompass_soak_2min PROPERTIES
  LABELS "soak;e2e" TIMEOUT 400
  ENVIRONMENT "GYROCOMPASS_BIN=$<TARGET_FILE:gyrocompass>;GYROCOMPASS_SOAK_DOMAIN=223;GYROCOMPASS_SOAK_WARMUP_S=40;GYROCOMPASS_SOAK_RSS_LIMIT_KIB=${soak_rss_limit_kib};GYROCOMPASS_SOAK_MAX_DEADLINE_MISSES=5")
