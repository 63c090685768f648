#pragma once

// The header now lives at <orca/formulation/ControlVariable.h>.
#include <orca/formulation/ControlVariable.h>
