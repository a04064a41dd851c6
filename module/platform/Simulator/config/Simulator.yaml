# Simulator platform: how often one robot's sensors and head camera are reported to its plant.
sensor_period: 0.01       # s, RawSensors (and GroundTruth) rate: 100 Hz
camera_period: 0.0333333  # s, head camera Image rate (30 Hz); 0 turns the camera off
labels: false             # render per-pixel class labels into each CameraGroundTruth
depth: false              # render per-pixel depth into each CameraGroundTruth
ground_truth: true        # emit GroundTruth with every RawSensors and CameraGroundTruth with every Image
servo_bus:                # the simulated Dynamixels' temperature (faults come from InjectServoFault messages)
  ambient_temperature: 40   # degrees C, what a healthy servo reads
  derating_temperature: 70  # degrees C, an overheating servo's torque starts falling here ...
  temperature_limit: 80     # degrees C, ... to minimum_torque just below this; at it: OVERHEATING_ERROR, torque off
  minimum_torque: 0.3       # fraction of the torque left just below the limit
