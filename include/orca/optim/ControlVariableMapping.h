#pragma once

// The header now lives at <orca/formulation/ControlVariableMapping.h>.
#include <orca/formulation/ControlVariableMapping.h>
