#pragma once

// This header now lives at orca/servo/CartesianAccelerationPID.h.
#include <orca/servo/CartesianAccelerationPID.h>
