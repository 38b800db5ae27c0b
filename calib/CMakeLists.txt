# calibration app
