$ Included by a LATERAL deck test: profile paths are relative to this file's directory.
WPROF ../lateral_cone20_wheel.txt
RPROF ../lateral_crown_rail.txt
