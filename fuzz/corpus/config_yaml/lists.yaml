bias:
  gyro_rad_s: [1e-6, 0, 0]
nmea:
  destination: udp://127.0.0.1:10110
  sentences: [hdt, ths]
