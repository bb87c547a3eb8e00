legs: [FL, FR, RL, RR]
robot_model: anymal_c
