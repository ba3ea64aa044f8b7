//! Costmap-lite: turns laser scans into obstacle circles (the paper section 3.1) and the `obstacle_layer` node.
