# A takeoff roll of the 400,000-lb transport over the synthetic three-track runway: from 20 kn with a
# constant acceleration of 2 m/s^2 to rotation at 150 kn (33.4 s, about 1,460 m; the run ends at rotation). Every wheel reads the track nearest its
# own lateral position (nose track for the nose wheels, the main tracks for the main wheels).
# The motion: keys follow docs/scenario-format.md (speed profiles, designed in the physics workstream).
name: takeoff-roll-measured-3track
description: Takeoff roll from 20 kn to 150 kn rotation over a three-track measured-style runway
aircraft: ../aircraft/transport-400k.yaml
runway: ../runways/measured-3track.yaml
start_x: 40 m
motion:
  type: takeoff
  start_speed: 20 kn
  acceleration: '2.0 m/s^2'
  rotation_speed: 150 kn
duration: 34 s
tire_model: pneumatic
criterion: 0.4 g
output:
  rate: 200 Hz
