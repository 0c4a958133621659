alignment:
  window_s: 60
  method: filter
