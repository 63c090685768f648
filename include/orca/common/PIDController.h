#pragma once

// This header now lives at orca/servo/PIDController.h.
#include <orca/servo/PIDController.h>
