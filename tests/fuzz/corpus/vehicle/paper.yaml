# The paper's treaded vehicle (Sivaramakrishnan, Littlefield, Bekris 2019; docs/treaded-vehicle.md): a skid-steer
# vehicle with the instantaneous centres of rotation of its treads 0.6 m apart, and maneuvers of 0.1 s to 5 s.
footprint:
  length: 0.9             # m, along the heading
  width: 0.6              # m, across the heading
track_width: 0.6          # m, between the treads' instantaneous centres of rotation (y_l - y_r)
icr_longitudinal: 0.0     # m, longitudinal offset of the body's instantaneous centre of rotation (side slip)
max_tread_speed: 0.7      # m/s, each tread
max_tread_acceleration: 0.2  # m/s^2, each tread: the control bounds
integrator: rk4           # rk4 or euler
integration_step: 0.0     # s; 0: one integration step per propagation step
propagation_step: 0.1     # s: control and collision-check resolution
maneuver_duration:
  min: 0.1                # s, a whole number of propagation steps
  max: 5.0                # s
