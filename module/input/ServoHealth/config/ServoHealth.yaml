# Servo health from the servos' own readings (input/ServoHealth).
missed_reads: 3              # consecutive reads (10 ms each) without a status packet: NO_ANSWER
warning_temperature: 70      # degrees C: HOT (a WARNING) from here (the simulated servo starts derating here)
temperature_hysteresis: 3    # degrees C: HOT clears this far below the warning temperature
tracking_error: 0.4          # rad: a servo commanded with torque this far from its goal ...
tracking_time: 0.25          # s: ... for this long is NOT_FOLLOWING (limp or blocked)
minimum_gain: 0.5            # only servos commanded with torque and at least this gain are checked for following
