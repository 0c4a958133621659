# hal: IMU backends. gyrocompass::hal links only the OS; the simulator (gyrocompass::hal_sim)
# additionally needs GeographicLib/Eigen for its physics; gyrocompass::sources is the URI factory.
# (filled in by the HAL work)
