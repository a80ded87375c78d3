#pragma once
// Sensor parameters read from the model's <custom> numerics (encoder.*, imu.*).
#include <mujoco/mujoco.h>

#include "sensors/encoder.h"
#include "sensors/imu.h"

namespace hongsim {

EncoderParams encoder_params_from_model(const mjModel* m);
ImuParams imu_params_from_model(const mjModel* m);

}  // namespace hongsim
