# The vehicle and logging shared by every experiment.
model: hong_he.xml
log_rate_hz: 200
seed: 1
