#pragma once

// The header now lives at <orca/strategy/ResolutionStrategy.h>.
#include <orca/strategy/ResolutionStrategy.h>
