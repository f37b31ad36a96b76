footprint: {length: 1.2, width: 0.8}
track_width: 0.7
max_tread_speed: 1.5
max_tread_acceleration: 0.5
propagation_step: 0.05
maneuver_duration: {min: 0.05, max: 2.0}
integrator: euler
