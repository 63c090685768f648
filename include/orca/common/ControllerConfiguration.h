#pragma once

// This header now lives at orca/configuration/ControllerConfiguration.h.
#include <orca/configuration/ControllerConfiguration.h>
