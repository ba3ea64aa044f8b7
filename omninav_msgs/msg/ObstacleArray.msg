# The obstacle circles the NMPC must avoid, all in header.frame_id (the world frame, e.g. odom or map).
std_msgs/Header header
Obstacle[] obstacles
