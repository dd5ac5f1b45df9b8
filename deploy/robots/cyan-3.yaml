# Robot 3 of team cyan (a field player), on its own computer:
#   deploy/launch/robot.sh deploy/robots/cyan-3.yaml
# Every key is explained in docs/deploy.md ("The robot file").
team: cyan               # the team's name, as the referee box spells it
robot: 3
team_size: 5
goalkeeper: 0            # the team's keeper runs keeper.yaml; -1: no keeper
start_pose: [-2.0, 2.0, 0.0]   # where it is placed: x, y [m], theta [rad], own goal at -x
control_hz: 50
report_s: 1.0            # a status line every second (0: none)
bus:
  domain: 0
  transport: network     # every interface, shared memory between local processes
  # The team's Discovery Server (deploy/launch/discovery-server.sh), by name or
  # IPv4 address; remove the key to discover by multicast on a wired LAN.
  discovery_server: coach-laptop.local:11811
devices:
  motor_board: {port: /dev/ttyUSB0, baud: 115200}
  kicker_board: {port: /dev/ttyUSB1, baud: 115200}
  gyro: motor_board      # the rate gyro sits on the motor board
  camera:
    source: /dev/video0  # a V4L2 device, or a video file for tests
    width: 320
    height: 240
    model: {height_m: 0.8, pitch_down_deg: 38, horizontal_fov_deg: 104, panels: 4, columns: 2, width_px: 320, height_px: 240}
