# The 2 min soak of issue 15 item 3 (scripts/soak.sh; the 1 h figures are in
# docs/performance.md): `gyrocompass run` at 1 kHz in real time with readers of every topic and
# a tether-profile reader, DDS domain 223. Judged with margins for a loaded 2-core machine: RSS
# after a 40 s warm-up may grow by at most 256 KiB (Cyclone's receive buffers are still being
# first touched then; the 1 h run judges 64 KiB), a few offered deadlines may be missed.
add_test(NAME gyrocompass_soak_2min
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/soak.sh 120 ${PROJECT_BINARY_DIR})
set_tests_properties(gyrocompass_soak_2min PROPERTIES
  LABELS "soak;e2e" TIMEOUT 400
  ENVIRONMENT "GYROCOMPASS_BIN=$<TARGET_FILE:gyrocompass>;GYROCOMPASS_SOAK_DOMAIN=223;GYROCOMPASS_SOAK_WARMUP_S=40;GYROCOMPASS_SOAK_RSS_LIMIT_KIB=256;GYROCOMPASS_SOAK_MAX_DEADLINE_MISSES=5")
