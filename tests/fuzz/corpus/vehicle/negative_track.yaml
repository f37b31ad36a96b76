footprint: {length: 0.9, width: 0.6}
track_width: -0.6
max_tread_speed: 0.7
max_tread_acceleration: 0.2
propagation_step: 0.1
maneuver_duration: {min: 0.1, max: 5.0}
