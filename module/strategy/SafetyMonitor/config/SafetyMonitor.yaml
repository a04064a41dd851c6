# The reaction to a failing servo (strategy/SafetyMonitor).
# The servos the robot stands on: a fault of one stops the play (stand still, or lie still when down); a fault of
# any other servo (arms, head) is logged and the robot keeps playing.
stop_for: [R_HIP_YAW, L_HIP_YAW, R_HIP_ROLL, L_HIP_ROLL, R_HIP_PITCH, L_HIP_PITCH, R_KNEE, L_KNEE,
           R_ANKLE_PITCH, L_ANKLE_PITCH, R_ANKLE_ROLL, L_ANKLE_ROLL]
stop_on_warning: true   # a hot (WARNING) leg servo stops too, before it derates to a shutdown
priority: 1000          # of the SafeStop root task: above every play
stop_timeout: 3.0       # s, the longest wait for the walk to stop before standing anyway
