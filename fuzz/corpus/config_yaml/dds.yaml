source: "sim://?duration=0"
dds:
  domain_id: 7
  profile: tether
