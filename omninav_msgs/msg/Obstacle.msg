# One obstacle as a circle (the paper's section 3.1), in the frame of the enclosing
# ObstacleArray's header. `radius` already includes the safety radius R.

# Where the obstacle comes from (field `source`).
uint8 SOURCE_SCAN=0     # detected from the laser scans; forgotten after the decay time
uint8 SOURCE_KNOWN=1    # a previously known obstacle (parameter list or the known-obstacles topic)

float64 x               # centre x (m)
float64 y               # centre y (m)
float64 radius          # circle radius (m), > 0
uint8 source            # one of SOURCE_*
uint32 id               # stable while the obstacle is tracked; unique within one array
builtin_interfaces/Time last_seen   # when a scan last confirmed it (known obstacles: when loaded)
