# estimator: calibration and north seeking; links only Eigen and GeographicLib.
# (filled in by the estimator work)
