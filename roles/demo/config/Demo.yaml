# Demo role configuration: every key with its default, unit and meaning
sensor_rate: 20       # Hz, how often the simulated sensor is read
filter_gain: 0.2      # 1, weight of a new reading in the running estimate (0 .. 1)
run_time: 3.0         # s, plant time after which the demo shuts itself down
