# component: the only layer that links Cyclone DDS; also the gyrocompass executable.
# (filled in by the component work)
